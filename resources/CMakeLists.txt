# filled by the simulator

# --- icons, desktop entry (h-shell) ---
# An object library so an executable that links it gets the resource initialiser without
# Q_INIT_RESOURCE.
qt6_add_resources(scantag_resources_rcc scantag.qrc)
add_library(scantag_resources OBJECT ${scantag_resources_rcc})
target_link_libraries(scantag_resources PRIVATE Qt6::Core)
install(FILES scantag.desktop DESTINATION share/applications)
install(FILES icons/scantag.svg DESTINATION share/icons/hicolor/scalable/apps)
# --- end icons, desktop entry ---
