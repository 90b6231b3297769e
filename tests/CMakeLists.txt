find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per folder of tests/unit (and one for tests/integration); each links
# only the engine components it uses.
function(mbm_test name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    MBM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    MBM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MBM_CLI_PATH="$<TARGET_FILE:mbm>"
    MBM_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-pictures")
  mbm_target_options(${name})
  if(MBM_SANITIZE OR MBM_SANITIZE_THREAD)
    # Tests that give work a time budget scale it by test::kSlowdown (fixture.h).
    target_compile_definitions(${name} PRIVATE MBM_SANITIZED=1)
  endif()
  # Labelled by program: scripts/sanitize.sh picks programs with ctest -L. Under the
  # sanitizers the longest tests (kill and resume of a whole generation) run several times
  # slower, past 600 s under ASan (MBM_SANITIZE_TESTS=all runs them).
  set(timeout 600)
  if(MBM_SANITIZE)
    set(timeout 1800)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${timeout} LABELS ${name})
endfunction()

mbm_test(test_core unit/core mbm_core)
mbm_test(test_model unit/model mbm_model)
mbm_test(test_scene unit/scene mbm_scene)
mbm_test(test_collision unit/collision mbm_collision)
mbm_test(test_fit unit/fit mbm_fit mbm_collision)
mbm_test(test_assets unit/assets mbm_collision)
mbm_test(test_ik unit/ik mbm_ik)
mbm_test(test_planning unit/planning mbm_planning)
mbm_test(test_integration integration mbm_planning)
mbm_test(test_benchmark unit/benchmark mbm_benchmark)
mbm_test(test_generate unit/generate mbm_generate)
mbm_test(test_report unit/report mbm_report)
mbm_test(test_image unit/image mbm_image)
mbm_test(test_render unit/render mbm_pictures mbm_generate)
mbm_test(test_editor unit/editor mbm_editor)
mbm_test(test_sensing unit/sensing mbm_sensing mbm_collision mbm_pictures mbm_generate)
if(MBM_BUILD_GUI)
  mbm_test(test_ui unit/ui mbm_ui)
endif()
target_link_libraries(test_assets PRIVATE urdfdom::urdfdom_model mbm_fit)
find_package(SQLite3 REQUIRED)
target_link_libraries(test_report PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json)  # databases, JSON
# The collision tests reach into the engine's internal headers (the fast path, its tables).
target_include_directories(test_collision PRIVATE ${PROJECT_SOURCE_DIR}/engine/collision)
target_link_libraries(test_collision PRIVATE PkgConfig::BULLET)
if(TARGET test_integration)
  target_link_libraries(test_integration PRIVATE mbm_image mbm_generate mbm_sensing mbm_report mbm_benchmark octomap SQLite::SQLite3 nlohmann_json::nlohmann_json)
  add_dependencies(test_integration mbm)
endif()

if(MBM_SANITIZE)
  # LD_PRELOADed by scripts/sanitize.sh into the editor's window tests (see the file). Built
  # without the sanitizers: it only replaces dlclose.
  add_library(mbm_keep_loaded SHARED sanitizer/keep_loaded.cpp)
endif()
