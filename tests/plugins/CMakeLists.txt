# Shared test plugins, all built into one folder the test loads.
set(test_plugin_dir ${CMAKE_CURRENT_BINARY_DIR}/shared-plugins)
function(toy_plugin name define id metadata_json)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}/meta.json "${metadata_json}")
  add_library(${name} MODULE ToyPlugins.cpp)
  set_target_properties(${name} PROPERTIES AUTOMOC ON LIBRARY_OUTPUT_DIRECTORY ${test_plugin_dir} PREFIX "lib")
  target_compile_definitions(${name} PRIVATE ${define} TOY_IMPORTER_ID="${id}"
    TOY_METADATA_FILE="${CMAKE_CURRENT_BINARY_DIR}/${name}/meta.json")
  target_link_libraries(${name} PRIVATE scantag::plugin_sdk)
endfunction()
toy_plugin(toy_good TOY_GOOD toy
  [=[{"id": "toy", "name": "Toy", "version": "0.1", "extensions": ["toy"], "kind": "importer"}]=])
toy_plugin(toy_bad_metadata TOY_BAD_METADATA toy-bad
  [=[{"id": "toy-bad", "name": "Bad", "version": "0.1", "kind": "importer"}]=])
toy_plugin(toy_wrong_id TOY_WRONG_ID toy-other
  [=[{"id": "toy-wrong", "name": "Wrong", "version": "0.1", "extensions": ["tw"], "kind": "importer"}]=])
# A shared library that is not a plugin at all.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/not_a_plugin.cpp "int scantag_not_a_plugin() { return 1; }\n")
add_library(not_a_plugin MODULE ${CMAKE_CURRENT_BINARY_DIR}/not_a_plugin.cpp)
set_target_properties(not_a_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${test_plugin_dir} PREFIX "lib")

scantag_add_test(NAME test_plugin_host LABEL plugins
  SOURCES test_plugin_host.cpp
  LIBS scantag::plugins)
target_compile_definitions(test_plugin_host PRIVATE SCANTAG_TEST_PLUGIN_DIR="${test_plugin_dir}"
  SCANTAG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_plugin_host toy_good toy_bad_metadata toy_wrong_id not_a_plugin)
