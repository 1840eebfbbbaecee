# scantag_plugin_sdk: what a plugin links besides scantag_core (Qt Core for QPluginLoader).
add_library(scantag_plugin_sdk STATIC PluginHost.cpp PluginHost.h PluginInterfaces.h)
add_library(scantag::plugin_sdk ALIAS scantag_plugin_sdk)
set_target_properties(scantag_plugin_sdk PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(scantag_plugin_sdk PUBLIC scantag::core Qt6::Core)
set(SCANTAG_PLUGIN_SDK_DIR ${CMAKE_CURRENT_SOURCE_DIR} PARENT_SCOPE)
