# scantag-sim: writes a simulated survey (scans, ground truth, RFID tags, target picks).
add_executable(scantag-sim main.cpp)
target_link_libraries(scantag-sim PRIVATE scantag::core CLI11::CLI11)
install(TARGETS scantag-sim RUNTIME DESTINATION bin)
