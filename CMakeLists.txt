cmake_minimum_required(VERSION 3.25)
# C is enabled because VTK's CMake config probes with the C compiler.
project(SemGrasp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SEMGRASP_WERROR "Treat warnings in SemGrasp's own code as errors" OFF)
option(SEMGRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEMGRASP_BUILD_TESTS "Build the test suites" ON)
option(SEMGRASP_BUILD_BENCH "Build the benchmarks" ON)
option(SEMGRASP_BUILD_GUI "Build the Qt6 + VTK widgets and the desktop app" ON)
option(SEMGRASP_FUZZ "Build the libFuzzer targets (clang; implies ASan + UBSan)" OFF)

include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)

# Models are found through one compile definition (tests and tools alike).
set(SEMGRASP_MODEL_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models")

add_subdirectory(core)
add_subdirectory(tools)
if(SEMGRASP_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
if(SEMGRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEMGRASP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
