# scantag-bench-import: import throughput of our readers side by side with PCL, Open3D and the fread
# floor (see docs/benchmarks.md). Built with the tests, never run by ctest at full size: the one
# test below is a smoke run on 20k points, so the benchmark (and its peers' code) cannot rot.
add_executable(scantag-bench-import ImportBench.cpp BenchFiles.cpp Measure.cpp PeerOpen3d.cpp PeerPcl.cpp)
target_link_libraries(scantag-bench-import PRIVATE scantag::core pcl_io pcl_common)
target_compile_options(scantag-bench-import PRIVATE -Wall -Wextra)

add_test(NAME bench_import_smoke
  COMMAND scantag-bench-import --points 20000 --runs 1 --dir ${SCANTAG_TEST_TMP}/bench)
set_tests_properties(bench_import_smoke PROPERTIES LABELS core TIMEOUT 300)

# Benchmarks: executables printing figures against a peer run side by side (not CTest tests).
add_executable(bench_icp bench_icp.cpp PeerPclIcp.cpp)
target_link_libraries(bench_icp PRIVATE scantag::core nlohmann_json::nlohmann_json
  pcl_registration pcl_features pcl_kdtree pcl_search pcl_common)
# Benchmarks: run by hand, never by CTest (timings on a shared machine are not pass/fail).
add_executable(bench_project bench_project.cpp)
target_link_libraries(bench_project PRIVATE scantag::core)
# The target solve and the 10-scan network adjustment (Google Benchmark), by hand like the others.
add_executable(bench_network bench_network.cpp)
target_link_libraries(bench_network PRIVATE scantag::core benchmark::benchmark)
