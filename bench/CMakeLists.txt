# Benchmarks (Google Benchmark) and the FCL baseline they compare against. The baseline is a
# library so that tests/integration can cross-check mbm's collision results against it.
find_package(fcl QUIET)
find_package(benchmark QUIET)
if(NOT fcl_FOUND OR NOT benchmark_FOUND)
  message(FATAL_ERROR "MBM_BUILD_BENCH needs FCL and Google Benchmark (Debian: libfcl-dev "
                      "libbenchmark-dev); install them or configure with -DMBM_BUILD_BENCH=OFF")
endif()

# A MoveIt-style FCL collision checker: bench/fcl_checker.h.
add_library(mbm_fcl_baseline STATIC fcl_checker.cpp)
target_include_directories(mbm_fcl_baseline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mbm_fcl_baseline PUBLIC mbm_collision PRIVATE fcl)
mbm_target_options(mbm_fcl_baseline)

# The revision the benchmark was built from, recorded in its output (at configure time).
execute_process(COMMAND git rev-parse --short HEAD
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE mbm_git_revision OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR NOT mbm_git_revision)
  set(mbm_git_revision "unknown")
endif()

# A benchmark program: its sources, the libraries it links, and where and what it was built from.
function(mbm_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    MBM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MBM_GIT_REVISION="${mbm_git_revision}"
    MBM_VERSION="${PROJECT_VERSION}"
    MBM_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
  mbm_target_options(${name})
endfunction()

mbm_bench(collision_bench SOURCES collision_bench.cpp LIBS mbm_fcl_baseline mbm_collision)
# The sphere kernel case times the layer alone (an internal header).
target_include_directories(collision_bench PRIVATE ${PROJECT_SOURCE_DIR}/engine/collision)
target_link_libraries(collision_bench PRIVATE PkgConfig::BULLET)

# The built-in box against its sensed OctoMap, mbm and FCL's OcTree (issue 14).
mbm_bench(sensed_collision_bench SOURCES sensed_collision_bench.cpp LIBS mbm_fcl_baseline mbm_sensing mbm_collision octomap)

# tests/ is processed before bench/: give the integration tests the baseline.
if(TARGET test_integration)
  target_link_libraries(test_integration PRIVATE mbm_fcl_baseline)
  target_compile_definitions(test_integration PRIVATE MBM_HAVE_FCL_BASELINE=1)
endif()

# Planning times with mbm's checker and the FCL baseline, and the runner's throughput.
mbm_bench(planning_bench SOURCES planning_bench.cpp fcl_planning.cpp LIBS mbm_fcl_baseline mbm_benchmark mbm_planning)

# Pictures of problems on OSMesa: per picture, per PNG, per contact sheet, real meshes.
mbm_bench(render_bench SOURCES render_bench.cpp LIBS mbm_pictures mbm_generate)
