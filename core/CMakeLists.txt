# scantag_core: all computation. C++20, Eigen public; PCL, OpenCV, JSON private.
# No Qt widgets and no VTK may ever be linked here.

set(core_base_sources
  base/Error.cpp
  geometry/Cloud.cpp
  geometry/Scan.cpp
  params/ParameterSet.cpp
)

# --- io (PLY, PTX) ---
set(core_io_sources
)

# --- sim (scene simulator) ---
set(core_sim_sources
)

# --- view support (screen picking, colouring, level of detail; no VTK) ---
set(core_view_sources
)

# --- pipeline: registration from picks, model.json ---
set(core_pipeline_sources
)

add_library(scantag_core STATIC
  ${core_base_sources} ${core_io_sources} ${core_sim_sources} ${core_view_sources} ${core_pipeline_sources})
add_library(scantag::core ALIAS scantag_core)
target_include_directories(scantag_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(scantag_core PUBLIC cxx_std_20)
target_compile_options(scantag_core PRIVATE -Wall -Wextra)
target_link_libraries(scantag_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(scantag_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
