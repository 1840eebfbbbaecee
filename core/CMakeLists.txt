# scantag_core: all computation. C++20, Eigen public; PCL, OpenCV, JSON private.
# No Qt widgets and no VTK may ever be linked here.

set(core_base_sources
  base/Error.cpp
  geometry/Cloud.cpp
  geometry/Scan.cpp
  geometry/Pose2DTrack.cpp
  params/ParameterSet.cpp
  params/ParamTable.cpp
)

# --- io (PLY, PTX) ---
set(core_io_sources
  io/IoSupport.cpp
  io/MappedFile.cpp
  io/PlyHeader.cpp
  io/PlyReader.cpp
  io/PlyWriter.cpp
  io/PtxReader.cpp
  io/PtxWriter.cpp
  io/ScanIO.cpp
  io/Importer.cpp
  io/ImporterRegistry.cpp
  io/BuiltinImporters.cpp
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
  sim/MoldingBuilder.cpp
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

# --- io: 2D-LiDAR rigs (h-rig) ---
list(APPEND core_io_sources
  io/rig/Kalman1D.cpp
  io/rig/RigLogText.cpp
  io/rig/RigLogIO.cpp
  io/rig/RotatingPlatformReader.cpp
  io/rig/TrolleyReader.cpp
)
list(APPEND core_sim_sources
  sim/RigSimulator.cpp
)
# --- sim: planar fiducial plates for the target fits (s3-icp) ---
list(APPEND core_sim_sources sim/TargetPlate.cpp)

# --- io: las (h-las) ---
list(APPEND core_io_sources
  io/las/LasHeader.cpp
  io/las/LasReader.cpp
)

# --- rfid (h-rfid): tag model, tag table CSV, EPC decoding, user-memory payload ---
set(core_rfid_sources
  rfid/Crc16.cpp
  rfid/CsvCells.cpp
  rfid/EpcDecoder.cpp
  rfid/HexBytes.cpp
  rfid/TagPayload.cpp
  rfid/TagRecord.cpp
  rfid/TagTableCsv.cpp
)
# --- rfid: reader-export import (tag-read importers, merge, robot inventory positions) ---
list(APPEND core_rfid_sources
  rfid/InventoryPositions.cpp
  rfid/LlrpReader.cpp
  rfid/ReaderCsv.cpp
  rfid/TagImport.cpp
  rfid/TagReadImporter.cpp
)

# --- io: pcd + ascii (h-pcd) ---
list(APPEND core_io_sources
  io/pcd/Lzf.cpp
  io/pcd/PcdHeader.cpp
  io/pcd/PcdReader.cpp
  io/ascii/AsciiLayout.cpp
  io/ascii/AsciiReader.cpp
)

# --- io: e57 (h-e57) ---
list(APPEND core_io_sources
  io/e57/E57Crc.cpp
  io/e57/E57PagedFile.cpp
  io/e57/E57Xml.cpp
  io/e57/E57Schema.cpp
  io/e57/E57RecordReader.cpp
  io/e57/E57ScanBuilder.cpp
  io/e57/E57Reader.cpp
)

# --- registration (h-reg): snapping, proposals, QA, network adjustment, ICP, report ---
set(core_registration_sources
  registration/detail/PointSearch.cpp
  registration/detail/SphereModel.cpp
  registration/detail/PlateFit.cpp
  registration/TargetFit.cpp
  registration/CheckerboardFit.cpp
  registration/SphereProposals.cpp
  registration/TargetQa.cpp
  registration/NetworkAdjustment.cpp
  registration/Icp.cpp
  registration/Registration.cpp
  registration/RegistrationReport.cpp
)

# --- poses.json reader (s3-structcore): `detect --poses` ---
set(core_poses_sources
  registration/PosesFile.cpp
)

# --- project (h-project): the .stproj file, SQLite + zstd point chunks ---
set(core_project_sources
  project/PointCodec.cpp
  project/ProjectSchema.cpp
  project/ProjectScans.cpp
  project/ProjectStore.cpp
  project/ProjectTables.cpp
  project/SourceChecksum.cpp
  project/Sqlite.cpp
)

# --- structure (h-struct): floor, ceiling, walls, occupancy labels, openings, columns, tags ---
# OpenCV stays private to these .cpp files. The fuzz build compiles them too: fuzz_detect runs
# detection on degenerate clouds.
set(core_structure_sources
  structure/StructureTypes.cpp
  structure/StructureParams.cpp
  structure/Preprocess.cpp
  structure/FloorCeiling.cpp
  structure/WallDetector.cpp
  structure/OccupancyLabeller.cpp
  structure/OpeningDetector.cpp
  structure/OpeningEdges.cpp
  structure/MoldingDetector.cpp
  structure/ColumnDetector.cpp
  structure/TagRefinement.cpp
  structure/StructureDetector.cpp
  structure/TopView.cpp
  model/StructureJson.cpp
  model/StructureCorrections.cpp model/Corrections.cpp
)

add_library(scantag_core STATIC
  ${core_base_sources} ${core_io_sources} ${core_sim_sources} ${core_view_sources} ${core_pipeline_sources} ${core_rfid_sources}
  ${core_registration_sources} ${core_poses_sources} ${core_project_sources} ${core_structure_sources})
add_library(scantag::core ALIAS scantag_core)
target_include_directories(scantag_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(scantag_core PUBLIC cxx_std_20)
target_compile_options(scantag_core PRIVATE -Wall -Wextra)
target_link_libraries(scantag_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json SQLite::SQLite3 zstd::libzstd_shared)
# Registration's private dependencies; none of them appears in a public header.
target_link_libraries(scantag_core PRIVATE Ceres::ceres nanoflann::nanoflann TBB::tbb opencv_core opencv_imgproc opencv_imgcodecs)
set_target_properties(scantag_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# OpenCV 4.6's headers mix enum types, which C++20 deprecates; silence that in our OpenCV users only.
set_source_files_properties(structure/WallDetector.cpp structure/OpeningDetector.cpp structure/ColumnDetector.cpp
  structure/StructureDetector.cpp PROPERTIES COMPILE_OPTIONS -Wno-deprecated-enum-enum-conversion)
