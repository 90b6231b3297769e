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
option(MBM_BUILD_GUI "Build the editor (needs Dear ImGui, GLFW, OpenGL)" OFF)
option(MBM_WERROR "Treat warnings as errors" OFF)
option(MBM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

include(cmake/MbmOptions.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)
find_package(Bullet REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(engine)
add_subdirectory(app)

if(MBM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MBM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
