# Tests mirror the tree. Each test executable registers with CTest through gtest_discover_tests and
# carries a label: core, plugins or gui. Data paths come in as compile definitions:
#   SCANTAG_SHARED_DATA  ../shared/data (real files written by other tools)
#   SCANTAG_TEST_TMP     a scratch folder inside the build tree
include(GoogleTest)
get_filename_component(SCANTAG_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(SCANTAG_TEST_TMP "${CMAKE_BINARY_DIR}/test-tmp")
file(MAKE_DIRECTORY ${SCANTAG_TEST_TMP})

# scantag_add_test(NAME name LABEL label SOURCES ... LIBS ...)
function(scantag_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE
    SCANTAG_SHARED_DATA="${SCANTAG_SHARED_DATA}"
    SCANTAG_TEST_TMP="${SCANTAG_TEST_TMP}"
    SCANTAG_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  # NO_PRETTY_VALUES: a parameterised test's CTest name is its name generator's, without the
  # printed parameter appended (which, for a struct gtest cannot print, held its padding bytes).
  gtest_discover_tests(${T_NAME} NO_PRETTY_VALUES PROPERTIES LABELS ${T_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(app)
if(SCANTAG_BUILD_GUI)
  add_subdirectory(widgets)
endif()
# Benchmarks (tests/bench) come with Google Benchmark's package; only their smoke runs are tests.
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
add_subdirectory(bench/structure) # scantag-bench-structure (h-struct)
