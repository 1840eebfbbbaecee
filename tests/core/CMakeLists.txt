scantag_add_test(NAME test_core_base LABEL core
  SOURCES test_result.cpp test_cloud.cpp test_params.cpp
  LIBS scantag::core)
scantag_add_test(NAME test_core_pipeline LABEL core
  SOURCES test_registration.cpp test_model.cpp
  LIBS scantag::core)
scantag_add_test(NAME test_core_export LABEL core
  SOURCES test_export.cpp
  LIBS scantag::core)

scantag_add_test(NAME test_core_view LABEL core
  SOURCES test_view_colouring.cpp test_view_lod.cpp test_view_pick.cpp test_view_camera.cpp
  LIBS scantag::core)

scantag_add_test(NAME test_core_io LABEL core
  SOURCES test_io_ptx.cpp test_io_ply.cpp test_io_roundtrip.cpp test_io_robustness.cpp test_io_mapped_file.cpp
  LIBS scantag::core)

scantag_add_test(NAME test_core_sim LABEL core
  SOURCES test_sim_scene.cpp test_sim_scans.cpp test_sim_outputs.cpp
  LIBS scantag::core nlohmann_json::nlohmann_json)
add_dependencies(test_core_sim scantag-sim) # SimTool tests run the binary

scantag_add_test(NAME test_core_io_las LABEL core
  SOURCES test_io_las.cpp test_io_las_synthetic.cpp test_io_las_robustness.cpp test_io_las_oracle.cpp
  LIBS scantag::core nlohmann_json::nlohmann_json)
target_compile_definitions(test_core_io_las PRIVATE
  SCANTAG_LAS_ORACLE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/oracles/las_oracle.cjs"
  SCANTAG_LAS_ORACLE_DIR="${CMAKE_BINARY_DIR}/oracles/las")

scantag_add_test(NAME test_core_io_e57 LABEL core
  SOURCES test_io_e57.cpp test_io_e57_robustness.cpp test_io_e57_oracle.cpp
  LIBS scantag::core nlohmann_json::nlohmann_json)
# the web-e57 oracle test needs <build>/oracles/e57 (or SCANTAG_E57_ORACLE_DIR at run time) to hold
# node_modules/web-e57 (installer/oracles.sh installs it); without it the test skips, and under
# CI=true it fails
target_compile_definitions(test_core_io_e57 PRIVATE
  SCANTAG_E57_ORACLE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/oracles/e57_oracle.mjs"
  SCANTAG_E57_ORACLE_DIR="${CMAKE_BINARY_DIR}/oracles/e57")

# --- rfid (h-rfid): tag table, EPC decoding, payload codec; the node-epc oracle test needs
# SCANTAG_NODE_EPC_DIR (or <build>/oracles/node-epc) to hold node_modules/node-epc: it skips
# without, and fails under CI=true ---
scantag_add_test(NAME test_core_rfid LABEL core
  SOURCES test_rfid_tagtable.cpp test_rfid_epc.cpp test_rfid_payload.cpp test_rfid_epc_oracle.cpp ../app/RunProcess.cpp
  LIBS scantag::core nlohmann_json::nlohmann_json)
target_compile_definitions(test_core_rfid PRIVATE
  SCANTAG_RFID_ORACLE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/oracles/node_epc_oracle.js"
  SCANTAG_RFID_ORACLE_DIR="${CMAKE_BINARY_DIR}/oracles/node-epc")

scantag_add_test(NAME test_core_io_pcd_ascii LABEL core
  SOURCES test_io_pcd.cpp test_io_pcd_synthetic.cpp test_io_pcd_windowed.cpp test_io_ascii.cpp test_io_ascii_numbers.cpp test_io_pcd_ascii_robustness.cpp test_io_pcd_ascii_oracle.cpp
  LIBS scantag::core)
target_compile_definitions(test_core_io_pcd_ascii PRIVATE
  SCANTAG_PCD_ORACLE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/oracles/open3d_summary.py")

scantag_add_test(NAME test_core_io_rigs LABEL core
  SOURCES test_rig_math.cpp test_rig_readers.cpp test_rig_sim.cpp
  LIBS scantag::core)
add_dependencies(test_core_io_rigs scantag-sim) # RigSimTool runs the binary
target_compile_definitions(test_core_io_rigs PRIVATE SCANTAG_SOURCE_DIR="${PROJECT_SOURCE_DIR}") # __FILE__ is relative under ccache base_dir

# --- rfid reader-export import (h-rfid): reader CSV, user-memory log, LLRP, merge, robot positions ---
scantag_add_test(NAME test_core_rfid_import LABEL core
  SOURCES test_rfid_reader_csv.cpp test_rfid_llrp.cpp test_rfid_import.cpp test_rfid_positions.cpp RfidRobotSim.h
  LIBS scantag::core)
target_compile_definitions(test_core_rfid_import PRIVATE SCANTAG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# --- registration (h-reg): snapping, proposals, network adjustment, QA, ICP on simulated rooms ---
scantag_add_test(NAME test_core_registration LABEL core
  SOURCES test_registration_targets.cpp test_registration_network.cpp test_registration_icp.cpp
    test_registration_checker.cpp test_registration_qa_thresholds.cpp test_registration_real.cpp
  LIBS scantag::core)
# --- project (h-project): the .stproj file; the crash test runs project_crash_child ---
scantag_add_test(NAME test_core_project LABEL core
  SOURCES test_project_store.cpp test_project_corrupt.cpp test_project_crash.cpp
  LIBS scantag::core SQLite::SQLite3 zstd::libzstd_shared)
add_executable(project_crash_child project_crash_child.cpp)
target_link_libraries(project_crash_child PRIVATE scantag::core)
add_dependencies(test_core_project project_crash_child)

# --- structure (h-struct): detection on simulated rooms, voxel grid, model.json section ---
scantag_add_test(NAME test_core_structure LABEL core
  SOURCES test_structure.cpp test_structure_units.cpp test_structure_openings.cpp test_structure_columns.cpp test_structure_real.cpp test_structure_moldings.cpp test_structure_walls.cpp test_structure_opening_edges.cpp test_structure_tags.cpp
  LIBS scantag::core)

# --- corrections (h16): structure corrections as operations on the model, corrections.json ---
scantag_add_test(NAME test_core_corrections LABEL core SOURCES test_model_corrections.cpp LIBS scantag::core)
target_compile_definitions(test_core_corrections PRIVATE SCANTAG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# --- layers: every include of core/, widgets/, app/, plugins/ against docs/layers.txt ---
# The second test runs the same check on a tree with six planted violations, so the check itself
# is shown to fail when it must.
add_test(NAME test_layers
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DLAYERS=${PROJECT_SOURCE_DIR}/docs/layers.txt
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
add_test(NAME test_layers_catches_plants
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/layers_fixture -DLAYERS=${PROJECT_SOURCE_DIR}/docs/layers.txt
          -DEXPECT_VIOLATIONS=6 -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
set_tests_properties(test_layers test_layers_catches_plants PROPERTIES LABELS core)

# --- parameters declared once (issue 16): every set's defaults, the derived structs, the drifts ---
scantag_add_test(NAME test_core_params LABEL core
  SOURCES test_params_declared.cpp test_params_drift.cpp test_param_table.cpp
  LIBS scantag::core)
target_compile_definitions(test_core_params PRIVATE SCANTAG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
