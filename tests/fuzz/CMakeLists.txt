# libFuzzer harnesses (MBM_FUZZ, clang): one program per format mbm parses, fuzz_NAME.
# scripts/fuzz.sh runs them on corpora seeded from tests/data and the built-in configs.
file(GLOB harnesses CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${harnesses})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  mbm_target_options(${name})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE mbm_report mbm_benchmark mbm_generate mbm_sensing mbm_planning)
endforeach()
