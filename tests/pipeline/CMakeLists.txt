poecal_add_test(pipeline_tests
  SOURCES
    test_error_field.cpp
    test_figures.cpp
    test_option_values.cpp
    test_workflow.cpp
  LIBS poecal::pipeline GTest::gmock)
