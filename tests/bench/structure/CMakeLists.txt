# scantag-bench-structure: time per structure stage on a simulated furnished room (>= 20 M points
# at the default 0.08 deg), with PCL's VoxelGrid run side by side on the same merged cloud, and
# the accuracy against the simulator's ground truth. Not run by ctest at full size; the smoke
# test runs it on a coarse scan so it cannot rot.
add_executable(scantag-bench-structure StructureBench.cpp)
target_link_libraries(scantag-bench-structure PRIVATE scantag::core pcl_filters pcl_common)
target_compile_options(scantag-bench-structure PRIVATE -Wall -Wextra)

# --check 1: the smoke run fails (exit 3) on its own accuracy and PCL-agreement limits, not only
# when it crashes.
add_test(NAME bench_structure_smoke COMMAND scantag-bench-structure --steps 0.4 --voxel-peer 0.02 --check 1)
set_tests_properties(bench_structure_smoke PROPERTIES LABELS core TIMEOUT 600)
