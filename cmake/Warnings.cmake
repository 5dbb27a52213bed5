# Strict warnings for SemGrasp's own targets only (third-party headers are SYSTEM).
function(semgrasp_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
    -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
    # GCC 12 reports false -Wrestrict positives inside libstdc++ string code (GCC PR 105329).
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  if(SEMGRASP_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
