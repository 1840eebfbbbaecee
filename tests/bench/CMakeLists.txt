# Benchmarks: executables printing figures against a peer run side by side (not CTest tests).
add_executable(bench_icp bench_icp.cpp)
target_link_libraries(bench_icp PRIVATE scantag::core nlohmann_json::nlohmann_json)
