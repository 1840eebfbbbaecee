scantag_add_test(NAME test_cli LABEL core
  SOURCES test_cli.cpp RunProcess.cpp
  LIBS scantag::core nlohmann_json::nlohmann_json)
add_dependencies(test_cli scantag-cli scantag-sim)

# --- GUI shell tests (h-shell); run under xvfb-run ---
if(SCANTAG_BUILD_GUI)
  scantag_add_test(NAME test_gui_shell LABEL gui
    SOURCES test_gui_qtapp.cpp test_gui_taskrunner.cpp test_gui_mainwindow.cpp test_gui_project.cpp GuiTestFiles.h
      test_gui_tags.cpp
    LIBS scantag::gui_app scantag::plugins scantag::widgets scantag_resources Qt6::Test)
  target_include_directories(test_gui_shell PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
# --- end GUI shell tests ---

# --- project file in the GUI (h-projgui); run under xvfb-run ---
if(SCANTAG_BUILD_GUI)
  scantag_add_test(NAME test_gui_projectfile LABEL gui
    SOURCES test_gui_qtapp.cpp test_gui_projectfile.cpp RunProcess.cpp GuiTestFiles.h
    LIBS scantag::gui_app scantag::plugins scantag::widgets scantag_resources Qt6::Test SQLite::SQLite3)
  target_include_directories(test_gui_projectfile PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(test_gui_projectfile scantag)
endif()
# --- end project file in the GUI ---

# --- scantag-cli tags (h-rfid) ---
scantag_add_test(NAME test_cli_tags LABEL core SOURCES test_cli_tags.cpp RunProcess.cpp LIBS scantag::core nlohmann_json::nlohmann_json)
add_dependencies(test_cli_tags scantag-cli)
target_compile_definitions(test_cli_tags PRIVATE SCANTAG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# --- scantag-cli register (h-reg) ---
scantag_add_test(NAME test_cli_register LABEL core SOURCES test_cli_register.cpp RunProcess.cpp LIBS scantag::core nlohmann_json::nlohmann_json)
add_dependencies(test_cli_register scantag-cli scantag-sim)

# --- scantag-cli run --project / project info (h-project) ---
scantag_add_test(NAME test_cli_project LABEL core SOURCES test_cli_project.cpp RunProcess.cpp LIBS scantag::core nlohmann_json::nlohmann_json)
add_dependencies(test_cli_project scantag-cli scantag-sim)

# --- run --detect (h-struct) ---
scantag_add_test(NAME test_cli_structure LABEL core SOURCES test_cli_structure.cpp RunProcess.cpp
  LIBS scantag::core nlohmann_json::nlohmann_json)
add_dependencies(test_cli_structure scantag-cli scantag-sim)

# --- Structure panel on the sample (s3-structgui); run under xvfb-run ---
if(SCANTAG_BUILD_GUI)
  scantag_add_test(NAME test_gui_structure LABEL gui
    SOURCES test_gui_qtapp.cpp test_gui_structure.cpp RunProcess.cpp
    LIBS scantag::gui_app scantag::plugins scantag::widgets scantag_resources Qt6::Test nlohmann_json::nlohmann_json)
  add_dependencies(test_gui_structure scantag-cli scantag-sim)
endif()

# --- scantag-cli edit --apply corrections.json (h16) ---
scantag_add_test(NAME test_cli_corrections LABEL core SOURCES test_cli_corrections.cpp RunProcess.cpp
  LIBS scantag::core nlohmann_json::nlohmann_json)
add_dependencies(test_cli_corrections scantag-cli)

# --- scantag-cli run --stages, unregistered scans, --corrections (h16) ---
scantag_add_test(NAME test_cli_stages LABEL core SOURCES test_cli_stages.cpp RunProcess.cpp
  LIBS scantag::core nlohmann_json::nlohmann_json)
add_dependencies(test_cli_stages scantag-cli scantag-sim)
