# One declaration per plugin; the plugin class and its metadata JSON are generated from it.
#
# scantag_add_importer_plugin(ID id CLASS ClassName NAME "Name" VERSION v EXTENSIONS ext...
#                             [KIND importer|tag-read-importer] [SOURCES file.cpp ...])
# scantag_add_exporter_plugin(ID id CLASS ClassName NAME "Name" VERSION v [EXTENSIONS ext...]
#                             [SOURCES file.cpp ...])
#
# Without SOURCES the plugin hands over scantag_core's built-in entry of that id
# (io::makeBuiltinImporter, rfid::makeBuiltinTagReadImporter, exports::makeBuiltinExporter).
# With SOURCES, those files implement the entry and define its factory, named after the class:
#   std::unique_ptr<scantag::exports::Exporter> createXyzExporterPlugin();   (CLASS XyzExporterPlugin)
# An exporter without EXTENSIONS writes a folder. Each call builds a static Qt plugin and records
# it for the generated Q_IMPORT_PLUGIN list (scantag_plugins).
function(_scantag_add_plugin caller)
  cmake_parse_arguments(P "" "ID;CLASS;NAME;VERSION;KIND" "EXTENSIONS;SOURCES" ${ARGN})
  if(NOT P_KIND)
    set(P_KIND importer)
  endif()
  # Per kind: interface, IID macro, entry type, built-in factory, its header.
  set(_kind_importer ImporterPlugin ScanTagImporterPlugin_iid scantag::io::Importer
      scantag::io::makeBuiltinImporter core/io/ImporterRegistry.h)
  set(_kind_tag-read-importer TagReadImporterPlugin ScanTagTagReadImporterPlugin_iid scantag::rfid::TagReadImporter
      scantag::rfid::makeBuiltinTagReadImporter core/rfid/TagReadImporter.h)
  set(_kind_exporter ExporterPlugin ScanTagExporterPlugin_iid scantag::exports::Exporter
      scantag::exports::makeBuiltinExporter core/export/ExporterRegistry.h)
  if(NOT P_KIND MATCHES "^(importer|tag-read-importer|exporter)$")
    message(FATAL_ERROR "${caller}: ${P_ID}: unknown KIND '${P_KIND}'")
  endif()
  list(GET _kind_${P_KIND} 0 PLUGIN_INTERFACE)
  list(GET _kind_${P_KIND} 1 PLUGIN_IID)
  list(GET _kind_${P_KIND} 2 entry)
  list(GET _kind_${P_KIND} 3 builtin)
  list(GET _kind_${P_KIND} 4 builtin_header)
  foreach(required ID CLASS NAME VERSION)
    if(NOT P_${required})
      message(FATAL_ERROR "${caller}: ${P_ID}: ${required} is required")
    endif()
  endforeach()
  if(NOT P_EXTENSIONS AND NOT P_KIND STREQUAL "exporter")
    message(FATAL_ERROR "${caller}: ${P_ID}: EXTENSIONS is required for an importer")
  endif()
  # Named after the class: an importer and an exporter may share an id ("ply").
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${P_CLASS})
  list(TRANSFORM P_EXTENSIONS PREPEND "\"" OUTPUT_VARIABLE quoted)
  list(TRANSFORM quoted APPEND "\"")
  list(JOIN quoted ", " ext_json)
  file(WRITE ${dir}/${P_CLASS}.json.tmp
    "{\"id\": \"${P_ID}\", \"name\": \"${P_NAME}\", \"version\": \"${P_VERSION}\", \"extensions\": [${ext_json}], \"kind\": \"${P_KIND}\"}\n")
  file(COPY_FILE ${dir}/${P_CLASS}.json.tmp ${dir}/${P_CLASS}.json ONLY_IF_DIFFERENT)
  set(PLUGIN_ID ${P_ID})
  set(PLUGIN_CLASS ${P_CLASS})
  set(PLUGIN_KIND ${P_KIND})
  set(PLUGIN_FUNCTION ${caller})
  if(P_SOURCES)
    set(PLUGIN_FACTORY_INCLUDE "")
    set(PLUGIN_FACTORY_DECLARATION "std::unique_ptr<${entry}> create${P_CLASS}(); // in ${P_SOURCES}\n")
    set(PLUGIN_FACTORY "create${P_CLASS}()")
  else()
    set(PLUGIN_FACTORY_INCLUDE "#include \"${builtin_header}\"\n")
    set(PLUGIN_FACTORY_DECLARATION "")
    set(PLUGIN_FACTORY "${builtin}(\"${P_ID}\")")
  endif()
  configure_file(${SCANTAG_PLUGIN_SDK_DIR}/GeneratedPlugin.cpp.in ${dir}/${P_CLASS}.cpp @ONLY)
  set(target scantag_plugin_${P_CLASS})
  add_library(${target} STATIC ${dir}/${P_CLASS}.cpp ${P_SOURCES})
  set_target_properties(${target} PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PRIVATE ${dir})
  target_compile_definitions(${target} PRIVATE QT_STATICPLUGIN)
  target_link_libraries(${target} PRIVATE scantag::plugin_sdk)
  set_property(GLOBAL APPEND PROPERTY SCANTAG_STATIC_PLUGINS ${P_CLASS})
  set_property(GLOBAL APPEND PROPERTY SCANTAG_STATIC_PLUGIN_TARGETS ${target})
endfunction()

function(scantag_add_importer_plugin)
  _scantag_add_plugin(importer ${ARGN})
endfunction()

function(scantag_add_exporter_plugin)
  _scantag_add_plugin(exporter KIND exporter ${ARGN})
endfunction()
