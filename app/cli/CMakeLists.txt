add_executable(scantag-cli main.cpp InfoCommand.cpp RunCommand.cpp RegisterCommand.cpp TagsCommand.cpp ProjectCommand.cpp DetectStage.cpp
  DetectCommand.cpp StageParams.cpp EditCommand.cpp)
target_link_libraries(scantag-cli PRIVATE scantag::core scantag::plugins CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(scantag-cli PRIVATE SCANTAG_VERSION="${PROJECT_VERSION}")
install(TARGETS scantag-cli RUNTIME DESTINATION bin)
