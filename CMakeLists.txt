cmake_minimum_required(VERSION 3.25)
# C is enabled because VTK's VTK::mpi target needs MPI::MPI_C (see shared stack notes).
project(ScanTagStudio VERSION 0.1.0 LANGUAGES C CXX DESCRIPTION "RFID-assisted semantic modelling of scanned rooms")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(SCANTAG_BUILD_GUI "Build the Qt6 GUI and widgets" ON)
option(SCANTAG_BUILD_TESTS "Build the tests" ON)
# Fuzz build (preset "fuzz"): core and the libFuzzer targets only, with clang and sanitizers.
option(SCANTAG_FUZZ "Build only scantag_core and the libFuzzer targets (needs clang)" OFF)

include(cmake/ScanTagDeps.cmake)

enable_testing()
if(SCANTAG_FUZZ)
  # fuzzer-no-link instruments every file we compile (core as well as the harnesses) for coverage,
  # so libFuzzer sees the parsers' branches; only the harnesses link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(core)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(app)
include(cmake/SampleProject.cmake)
if(SCANTAG_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(resources)
endif()
if(SCANTAG_BUILD_TESTS)
  add_subdirectory(tests)
endif()
include(installer/Packaging.cmake)
