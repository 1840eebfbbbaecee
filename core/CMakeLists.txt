# scantag_core: all computation. C++20, Eigen public; PCL, OpenCV, JSON private.
# No Qt widgets and no VTK may ever be linked here.

# Sources by folder, in the layer order docs/layers.txt states (a folder includes only the folders
# listed before it there; the test_layers CTest test checks every include). The fuzz build
# (SCANTAG_FUZZ) compiles all of it too: fuzz_detect runs detection on degenerate clouds.
# --- base: errors, results, file and number helpers, the Registry template ---
set(core_base_sources
  base/Error.cpp
  base/FileIO.cpp
  base/NumberText.cpp
  base/FormatInfo.cpp
)
# --- geometry: Cloud, Scan, poses ---
set(core_geometry_sources
  geometry/Cloud.cpp
  geometry/Scan.cpp
  geometry/Pose2DTrack.cpp
)
# --- params: typed parameter sets ---
set(core_params_sources
  params/ParameterSet.cpp
  params/ParamTable.cpp
)
# --- view: screen picking, colouring, level of detail, camera (no VTK) ---
set(core_view_sources
  view/Colouring.cpp
  view/LevelOfDetail.cpp
  view/ScreenPick.cpp
  view/TurntableCamera.cpp
  view/RobustBounds.cpp
)
# --- io: scan importers: PLY, PTX, E57, LAS, PCD, ASCII, 2D-LiDAR rig logs; PLY and PTX writers ---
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
  io/rig/Kalman1D.cpp
  io/rig/RigLogText.cpp
  io/rig/RigLogIO.cpp
  io/rig/RotatingPlatformReader.cpp
  io/rig/TrolleyReader.cpp
  io/las/LasHeader.cpp
  io/las/LasReader.cpp
  io/pcd/Lzf.cpp
  io/pcd/PcdHeader.cpp
  io/pcd/PcdReader.cpp
  io/ascii/AsciiLayout.cpp
  io/ascii/AsciiReader.cpp
  io/e57/E57Crc.cpp
  io/e57/E57PagedFile.cpp
  io/e57/E57Xml.cpp
  io/e57/E57Schema.cpp
  io/e57/E57RecordReader.cpp
  io/e57/E57ScanBuilder.cpp
  io/e57/E57Reader.cpp
)
# --- rfid: tag model, tag table CSV, EPC decoding, user-memory payload, tag-read importers ---
set(core_rfid_sources
  rfid/Crc16.cpp
  rfid/CsvCells.cpp
  rfid/EpcDecoder.cpp
  rfid/HexBytes.cpp
  rfid/TagPayload.cpp
  rfid/TagRecord.cpp
  rfid/TagTableCsv.cpp
  rfid/InventoryPositions.cpp
  rfid/LlrpReader.cpp
  rfid/ReaderCsv.cpp
  rfid/TagImport.cpp
  rfid/TagReadImporter.cpp
)
# --- sim: scene and scan simulator ---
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
  sim/RigSimulator.cpp
  sim/TargetPlate.cpp
)
# --- structure: floor, ceiling, walls, occupancy labels, openings, columns, mouldings, tags ---
# OpenCV stays private to these .cpp files.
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
)
# --- model: model.json (the structure section is written by model/StructureJson) ---
set(core_model_sources
  model/Model.cpp
  model/StructureJson.cpp
  model/StructureCorrections.cpp model/Corrections.cpp
)
# --- registration: picks, target fits, proposals, QA, network adjustment, ICP, report, poses.json ---
set(core_registration_sources
  registration/Picks.cpp
  registration/RigidSolve.cpp
  registration/PickRegistration.cpp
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
  registration/PosesFile.cpp
)
# --- project: the .stproj file, SQLite + zstd point chunks ---
set(core_project_sources
  project/PointCodec.cpp
  project/ProjectSchema.cpp
  project/ProjectScans.cpp
  project/ProjectStore.cpp
  project/ProjectTables.cpp
  project/SourceChecksum.cpp
  project/Sqlite.cpp
)
# --- export: the Exporter interface and the built-in exporters ---
set(core_export_sources
  export/ExporterRegistry.cpp
  export/BuiltinExporters.cpp
)

add_library(scantag_core STATIC
  ${core_base_sources} ${core_geometry_sources} ${core_params_sources} ${core_view_sources} ${core_io_sources} ${core_rfid_sources} ${core_sim_sources}
  ${core_structure_sources} ${core_model_sources} ${core_registration_sources} ${core_project_sources} ${core_export_sources})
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
