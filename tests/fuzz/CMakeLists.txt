# libFuzzer targets, one per reader of outside data (preset "fuzz", Debian's clang; see
# scripts/fuzz.sh). The whole tree is built with -fsanitize=fuzzer-no-link,address,undefined.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/targets.txt SEMGRASP_FUZZ_TARGETS REGEX "^[a-z0-9_]+$")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets.txt)
add_library(semgrasp_fuzz_support STATIC fuzz_support.cpp)
target_include_directories(semgrasp_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR})
foreach(t ${SEMGRASP_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE semgrasp_cli semgrasp_fuzz_support)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
