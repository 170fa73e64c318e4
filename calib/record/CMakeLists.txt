# poecal::record: result.json, compare.json and run_log.json as plain structs
# and their JSON, one piece of code for the writer and the reader. Depends on
# nlohmann_json and fmt only (nothing else of poecal), so that the reports
# read a record without knowing how it was computed.
add_library(poecal_record
  src/compare_json.cpp
  src/compare_record.cpp
  src/json_document.cpp
  src/json_reader.cpp
  src/json_where.cpp
  src/result_json.cpp
  src/result_record.cpp
)
poecal_library(poecal_record record)
target_include_directories(poecal_record PRIVATE src)
target_link_libraries(poecal_record PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
