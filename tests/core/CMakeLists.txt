scantag_add_test(NAME test_core_base LABEL core
  SOURCES test_result.cpp test_cloud.cpp test_params.cpp
  LIBS scantag::core)
scantag_add_test(NAME test_core_pipeline LABEL core
  SOURCES test_registration.cpp test_model.cpp
  LIBS scantag::core)

scantag_add_test(NAME test_core_view LABEL core
  SOURCES test_view_colouring.cpp test_view_lod.cpp test_view_pick.cpp test_view_camera.cpp
  LIBS scantag::core)

scantag_add_test(NAME test_core_io LABEL core
  SOURCES test_io_ptx.cpp test_io_ply.cpp test_io_roundtrip.cpp test_io_robustness.cpp
  LIBS scantag::core)

scantag_add_test(NAME test_core_sim LABEL core
  SOURCES test_sim_scene.cpp test_sim_scans.cpp test_sim_outputs.cpp
  LIBS scantag::core nlohmann_json::nlohmann_json)
add_dependencies(test_core_sim scantag-sim) # SimTool tests run the binary
