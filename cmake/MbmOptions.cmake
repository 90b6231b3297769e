# One warnings list for every mbm target: mbm_target_options(target).
function(mbm_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 reports false -Wrestrict positives inside libstdc++ string code.
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(MBM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(MBM_SANITIZE)
    # Every UBSan report is an error (the test fails), not a message that scrolls by.
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all)
  endif()
  if(MBM_SANITIZE_THREAD)
    target_compile_options(${target} PRIVATE -fsanitize=thread -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=thread)
  endif()
  if(MBM_FUZZ)
    # Coverage for libFuzzer in everything the harnesses call (the harnesses link -fsanitize=fuzzer).
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()
