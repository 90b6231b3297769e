cmake_minimum_required(VERSION 3.25)
project(mbm VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(MBM_BUILD_TESTS "Build the tests" ON)
option(MBM_BUILD_BENCH "Build the benchmarks (needs Google Benchmark and FCL)" ON)
option(MBM_BUILD_GUI "Build the editor, mbm editor (needs Dear ImGui, GLFW, OpenGL)" ON)
option(MBM_WERROR "Treat warnings as errors" OFF)
option(MBM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(MBM_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
option(MBM_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; with MBM_SANITIZE)" OFF)
if(MBM_SANITIZE AND MBM_SANITIZE_THREAD)
  message(FATAL_ERROR "MBM_SANITIZE and MBM_SANITIZE_THREAD cannot be combined (ASan and TSan exclude each other)")
endif()
if(MBM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MBM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

include(cmake/MbmOptions.cmake)
include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(CLI11 REQUIRED)
find_package(ompl REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(engine)
if(MBM_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

# The C++ API as a CMake package: `find_package(mbm)` then link mbm::benchmark (or any other
# component). Installs the engine libraries, engine/include/mbm and mbmConfig.cmake, which
# finds the libraries' own dependencies again (cmake/mbmConfig.cmake.in).
include(CMakePackageConfigHelpers)
set(MBM_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mbm)
get_property(mbm_components GLOBAL PROPERTY MBM_COMPONENTS)
install(TARGETS ${mbm_components} EXPORT mbmTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY engine/include/mbm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(EXPORT mbmTargets NAMESPACE mbm:: DESTINATION ${MBM_CMAKE_INSTALL_DIR})
configure_package_config_file(cmake/mbmConfig.cmake.in ${PROJECT_BINARY_DIR}/mbmConfig.cmake
                              INSTALL_DESTINATION ${MBM_CMAKE_INSTALL_DIR}
                              PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mbmConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mbmConfig.cmake ${PROJECT_BINARY_DIR}/mbmConfigVersion.cmake
        DESTINATION ${MBM_CMAKE_INSTALL_DIR})

if(MBM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MBM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MBM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
