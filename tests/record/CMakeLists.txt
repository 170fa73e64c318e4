# The record's files: the golden files' bytes, round trips in process, older
# files, the readers' messages and with_references.
poecal_add_test(record_tests
  SOURCES
    test_golden_files.cpp
    test_messages.cpp
    test_older_files.cpp
    test_references.cpp
    test_round_trip.cpp
    sample_records.cpp
  LIBS poecal::record nlohmann_json::nlohmann_json)
target_compile_definitions(record_tests PRIVATE RECORD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
