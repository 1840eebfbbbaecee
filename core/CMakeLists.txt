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
  io/IoSupport.cpp
  io/PlyHeader.cpp
  io/PlyReader.cpp
  io/PlyWriter.cpp
  io/PtxReader.cpp
  io/PtxWriter.cpp
  io/ScanIO.cpp
)

# --- sim (scene simulator) ---
set(core_sim_sources
  sim/Epc.cpp
  sim/GroundTruthJson.cpp
  sim/PicksCsv.cpp
  sim/PlanGeometry.cpp
  sim/Primitive.cpp
  sim/RayCaster.cpp
  sim/RoomFurnisher.cpp
  sim/RoomShellBuilder.cpp
  sim/ScanSimulator.cpp
  sim/ScannerPlacement.cpp
  sim/SceneGenerator.cpp
  sim/SceneTags.cpp
  sim/SimulationWriter.cpp
  sim/TagsCsv.cpp
)

# --- view support (screen picking, colouring, level of detail; no VTK) ---
set(core_view_sources
  view/Colouring.cpp
  view/LevelOfDetail.cpp
  view/ScreenPick.cpp
  view/TurntableCamera.cpp
  view/RobustBounds.cpp
)

# --- pipeline: registration from picks, model.json ---
set(core_pipeline_sources
  model/Model.cpp
  registration/Picks.cpp
  registration/RigidSolve.cpp
  registration/PickRegistration.cpp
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
