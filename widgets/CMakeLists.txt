# scantag_widgets: Qt6 widgets and our own VTK bridge. Never VTK::GUISupportQt (Qt5 in Debian).

# --- view ---
set(widgets_view_sources
  view/PointCloudView.cpp
  view/PointCloudView.h
  view/PickResult.h
  view/ScanLayer.cpp
  view/ScanLayer.h
  view/Marker.h
  view/MarkerLayer.cpp
  view/MarkerLayer.h
  view/TargetGlyph.h
  view/TargetLayer.cpp
  view/TargetLayer.h
  view/StructureScene.h
  view/StructureLayer.cpp
  view/StructureLayer.h
)
set(widgets_view_vtk_modules
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType)
# --- end view ---

# --- panels and shell (h-shell) ---
set(widgets_shell_sources
  tasks/TaskRunner.cpp tasks/TaskRunner.h
  tasks/TaskStatusWidget.cpp tasks/TaskStatusWidget.h
  panels/LogPanel.cpp panels/LogPanel.h
  panels/ScansPanel.cpp panels/ScansPanel.h
  panels/StatePanel.cpp panels/StatePanel.h
  panels/RegistrationPanel.cpp panels/RegistrationPanel.h
  panels/StructurePanel.cpp panels/StructurePanel.h
  panels/TagsPanel.cpp panels/TagsPanel.h
  panels/ReviewPanel.cpp panels/ReviewPanel.h
  panels/WelcomePanel.cpp panels/WelcomePanel.h
  shell/ScanCollection.cpp shell/ScanCollection.h
  shell/ScanLoader.cpp shell/ScanLoader.h
  shell/RecentFiles.cpp shell/RecentFiles.h
  shell/MessageBar.cpp shell/MessageBar.h
  shell/SceneStatusLabel.cpp shell/SceneStatusLabel.h
)
set(widgets_shell_libs
  nlohmann_json::nlohmann_json
)
# --- end panels and shell ---

# --- tags panel (h-tagsgui) ---
set(widgets_tags_sources
  shell/TagCollection.cpp shell/TagCollection.h
  panels/TagFields.cpp panels/TagFields.h
  panels/TagCommands.cpp panels/TagCommands.h
  panels/TagTableModel.cpp panels/TagTableModel.h
  panels/TagMarkerLink.cpp panels/TagMarkerLink.h
)
# --- end tags panel ---

# --- registration panel (s3-reggui) ---
set(widgets_registration_sources
  shell/PickCollection.cpp shell/PickCollection.h
  panels/CorrespondenceModel.cpp panels/CorrespondenceModel.h
  panels/RegistrationCommands.cpp panels/RegistrationCommands.h
  panels/RegistrationActions.cpp
)
# --- end registration panel ---
# --- structure panel (s3-structgui) ---
set(widgets_structure_sources
  shell/StructureCollection.cpp shell/StructureCollection.h
  shell/StructureRecords.cpp
  panels/StructureColours.h
  panels/StructureCommands.cpp panels/StructureCommands.h
  panels/StructureListModel.cpp panels/StructureListModel.h
  panels/StructureEditBox.cpp panels/StructureEditBox.h
  panels/OccupancyImageView.cpp panels/OccupancyImageView.h
  panels/StructureViewLink.cpp panels/StructureViewLink.h
)
# --- end structure panel ---
# --- project document (h-projgui) ---
set(widgets_project_sources
  shell/ProjectDocument.cpp shell/ProjectDocument.h
  shell/ProjectRecovery.cpp shell/ProjectRecovery.h
  shell/SessionPart.h
)
# --- end project document ---

# --- parameter forms (lead) ---
set(widgets_params_sources
  params/ParameterForm.cpp
  params/ParameterForm.h
  params/SessionParameters.cpp
  params/SessionParameters.h
)
# --- end parameter forms ---

add_library(scantag_widgets STATIC ${widgets_view_sources} ${widgets_shell_sources} ${widgets_tags_sources}
  ${widgets_registration_sources} ${widgets_params_sources} ${widgets_structure_sources}
  ${widgets_project_sources})
add_library(scantag::widgets ALIAS scantag_widgets)
set_target_properties(scantag_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(scantag_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(scantag_widgets PRIVATE -Wall -Wextra)
target_link_libraries(scantag_widgets
  PUBLIC Qt6::Widgets scantag::core
  PRIVATE ${widgets_view_vtk_modules} ${widgets_shell_libs})
# Registers the OpenGL render window and mapper factories; without it VTK creates nothing.
vtk_module_autoinit(TARGETS scantag_widgets MODULES ${widgets_view_vtk_modules})
