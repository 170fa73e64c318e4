# poecal::io: measurement CSV, model JSON, URDF (urdfdom, which reads the XML
# with tinyxml), number parsing, staged output folders.
add_library(poecal_io
  src/csv_lines.cpp
  src/json_document.cpp
  src/measurement_columns.cpp
  src/measurement_csv.cpp
  src/model_export.cpp
  src/model_file.cpp
  src/model_file_write.cpp
  src/folder_swap.cpp
  src/input_guard.cpp
  src/numbers.cpp
  src/output_folder.cpp
  src/urdf_export.cpp
  src/urdf_joint_graph.cpp
  src/urdf_meshes.cpp
  src/urdf_model.cpp
)
add_library(poecal::io ALIAS poecal_io)
target_include_directories(poecal_io PUBLIC include PRIVATE src)
target_link_libraries(poecal_io
  PUBLIC poecal::estimate
  PRIVATE nlohmann_json::nlohmann_json urdfdom::urdfdom_model poecal_warnings)
