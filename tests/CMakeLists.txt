find_package(GTest REQUIRED)
find_package(SQLite3 REQUIRED)  # the database tests inspect and damage files directly
include(GoogleTest)

# One executable per label folder; a new test file in a folder needs no edit here.
#   unit/   fast, no display, no OSMesa: what the sanitizer preset runs
#   render/ needs the OSMesa backend (software GL, no X server)
#   cli/    runs `semgrasp` commands in-process on bundled objects
#   slow/   whole-pipeline runs over bundled objects (full maps, evaluations)
set(SEMGRASP_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/test-output")
function(semgrasp_test_suite folder label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target semgrasp_${folder}_tests)
  add_executable(${target} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/support/cli_run.cpp)
  target_link_libraries(${target} PRIVATE semgrasp_cli GTest::gtest GTest::gtest_main SQLite::SQLite3)
  target_compile_definitions(${target} PRIVATE
    SEMGRASP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SEMGRASP_TEST_OUTPUT_DIR="${SEMGRASP_TEST_OUTPUT_DIR}"
    SEMGRASP_BIN="$<TARGET_FILE:semgrasp>")  # for tests that need separate processes
  add_dependencies(${target} semgrasp)
  semgrasp_warnings(${target})
  gtest_discover_tests(${target} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

semgrasp_test_suite(unit unit)
# GCC 12 warns "may be used uninitialized" inside libstdc++'s <regex> once it is instrumented by
# the sanitizers; the same code is clean in the plain build. Only this file uses <regex>.
if(SEMGRASP_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(unit/test_layering.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
semgrasp_test_suite(render render)
semgrasp_test_suite(cli unit)
semgrasp_test_suite(slow slow)

# gui/: the Qt6 + VTK widgets and the main window, driven like a person. Tests with a 3-D view
# need an X server (run CTest under xvfb-run, one server for the run; see scripts/run-tests.sh);
# the others pick Qt's offscreen platform themselves.
if(SEMGRASP_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  file(GLOB gui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
  if(gui_sources)
    add_executable(semgrasp_gui_tests ${gui_sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/support/cli_run.cpp)
    set_target_properties(semgrasp_gui_tests PROPERTIES AUTOMOC ON)
    target_link_libraries(semgrasp_gui_tests PRIVATE semgrasp_gui semgrasp_cli Qt6::Test GTest::gtest SQLite::SQLite3)
    target_compile_definitions(semgrasp_gui_tests PRIVATE
      SEMGRASP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
      SEMGRASP_TEST_OUTPUT_DIR="${SEMGRASP_TEST_OUTPUT_DIR}"
      SEMGRASP_FRAMES_DIR="${PROJECT_SOURCE_DIR}/resources/frames"
      SEMGRASP_APP_BIN="$<TARGET_FILE:semgrasp-app>")
    if(SEMGRASP_SANITIZE)
      # tests/gui/keep_dri_driver.cpp: Mesa's DRI driver stays loaded until LeakSanitizer runs.
      find_file(SEMGRASP_DRI_DRIVER swrast_dri.so PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib/dri NO_DEFAULT_PATH)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_runtime
                      OUTPUT_STRIP_TRAILING_WHITESPACE)
      if(SEMGRASP_DRI_DRIVER)
        target_compile_definitions(semgrasp_gui_tests PRIVATE SEMGRASP_DRI_DRIVER="${SEMGRASP_DRI_DRIVER}"
                                   SEMGRASP_ASAN_RUNTIME="${asan_runtime}")
      endif()
    endif()
    add_dependencies(semgrasp_gui_tests semgrasp-app)
    semgrasp_warnings(semgrasp_gui_tests)
    # One X server serves the whole run, and it has one pointer: GUI tests run one at a time
    # (beside the other labels), so no test's pointer moves land in another's window.
    gtest_discover_tests(semgrasp_gui_tests PROPERTIES LABELS gui RESOURCE_LOCK x_display DISCOVERY_TIMEOUT 60)
  endif()
endif()

# LeakSanitizer's tracer crash at exit (issue 24; docs/reliability.md): the smallest program that
# shows it, run with the asan preset's ASAN_OPTIONS, which must carry the workaround.
if(SEMGRASP_SANITIZE)
  add_test(NAME LsanTracer.DynamicTlsAtExit
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/lsan-tracer-repro.sh --check)
  set_tests_properties(LsanTracer.DynamicTlsAtExit PROPERTIES LABELS unit
                       ENVIRONMENT "CC=${CMAKE_C_COMPILER}")
endif()

if(SEMGRASP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
