# Benchmarks: run by hand, never by CTest (timings on a shared machine are not pass/fail).
add_executable(bench_project bench_project.cpp)
target_link_libraries(bench_project PRIVATE scantag::core)
