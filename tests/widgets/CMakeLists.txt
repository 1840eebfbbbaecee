# GUI tests: need an X display (run under xvfb-run -a -s "-screen 0 1920x1080x24"); label gui.
scantag_add_test(NAME test_widgets_view LABEL gui
  SOURCES test_point_cloud_view.cpp ViewTestScene.cpp QtAppEnvironment.cpp
  LIBS scantag::widgets Qt6::Test)

# Not a test: prints frame and pick times for a 20 M point scene (run by hand under Xvfb).
add_executable(bench_point_cloud_view bench_point_cloud_view.cpp ViewTestScene.cpp)
target_link_libraries(bench_point_cloud_view PRIVATE scantag::widgets Qt6::Test)

# Parameter forms: plain Qt widgets (no VTK), still labelled gui since they need a QApplication.
scantag_add_test(NAME test_widgets_params LABEL gui
  SOURCES test_parameter_form.cpp test_panel_parameters.cpp QtAppEnvironment.cpp
  LIBS scantag::widgets Qt6::Test)

# The Tags panel: table, editing with undo, import/export, markers, search and fly-to (h-tagsgui).
scantag_add_test(NAME test_widgets_tags LABEL gui
  SOURCES test_tags_panel.cpp ViewTestScene.cpp QtAppEnvironment.cpp
  LIBS scantag::widgets Qt6::Test)

# The Registration panel: picking with snapping, proposals, solve, undo, exports (s3-reggui).
scantag_add_test(NAME test_widgets_registration LABEL gui
  SOURCES test_registration_panel.cpp ViewTestScene.cpp QtAppEnvironment.cpp
  LIBS scantag::widgets Qt6::Test)

# Structure corrections and their project records on a hand-made room (s3-structgui).
scantag_add_test(NAME test_widgets_structure LABEL gui
  SOURCES test_structure_edits.cpp QtAppEnvironment.cpp
  LIBS scantag::widgets)
