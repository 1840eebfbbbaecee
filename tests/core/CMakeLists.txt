scantag_add_test(NAME test_core_base LABEL core
  SOURCES test_result.cpp test_cloud.cpp test_params.cpp
  LIBS scantag::core)
