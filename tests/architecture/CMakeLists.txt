# The architecture test: the source tree read as text against the table of
# libraries and their allowed dependencies (test_layering.cpp), and the checker
# tested on made-up trees (test_checker.cpp). It links no poecal library, so it
# builds and runs while the libraries are being moved.
poecal_add_test(architecture_tests
  SOURCES
    architecture.cpp
    function_scan.cpp
    layering.cpp
    placement.cpp
    size_rules.cpp
    source_text.cpp
    source_tree.cpp
    violation.cpp
    test_checker.cpp
    test_function_scan.cpp
    test_layering.cpp)
