# The desktop application. MainWindow and friends live in a library so the GUI tests can build
# windows without the executable's main().
add_library(scantag_gui_app STATIC
  MainWindow.cpp MainWindow.h
  ProjectActions.cpp ProjectActions.h
  SampleProject.cpp SampleProject.h
  StartupOptions.cpp StartupOptions.h
  ScreenshotTaker.cpp ScreenshotTaker.h)
add_library(scantag::gui_app ALIAS scantag_gui_app)
set_target_properties(scantag_gui_app PROPERTIES AUTOMOC ON)
target_compile_options(scantag_gui_app PRIVATE -Wall -Wextra)
target_link_libraries(scantag_gui_app PUBLIC scantag::widgets scantag::plugin_sdk Qt6::Widgets)
target_compile_definitions(scantag_gui_app PRIVATE
  SCANTAG_VERSION="${PROJECT_VERSION}"
  SCANTAG_SAMPLE_DIR="${CMAKE_BINARY_DIR}/sample"
  SCANTAG_INSTALL_PREFIX="${CMAKE_INSTALL_PREFIX}")

add_executable(scantag main.cpp)
target_compile_options(scantag PRIVATE -Wall -Wextra)
target_compile_definitions(scantag PRIVATE SCANTAG_VERSION="${PROJECT_VERSION}")
# scantag_resources (icons) is an object library from resources/, so its static initialiser is linked in.
# scantag::plugins is an object library (the Q_IMPORT_PLUGIN list): it must be linked by each
# executable itself, since objects inside a static library that nothing references are dropped.
target_link_libraries(scantag PRIVATE scantag::gui_app scantag::plugins scantag::widgets Qt6::Widgets scantag_resources)
install(TARGETS scantag RUNTIME DESTINATION bin)
