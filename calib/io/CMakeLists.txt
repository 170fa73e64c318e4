# poecal::io: measurement CSV, model JSON, URDF (urdfdom, which reads the XML
# with tinyxml), number parsing, staged output folders.
# The URDF joint-graph check reads the XML itself, before urdfdom links the
# joints (urdf_joint_graph.cpp).

add_library(poecal_io
  src/csv_lines.cpp
  src/dependency_versions.cpp
  src/json_document.cpp
  src/column_units.cpp
  src/measurement_columns.cpp
  src/measurement_csv.cpp
  src/measurement_units.cpp
  src/model_export.cpp
  src/model_file.cpp
  src/model_file_write.cpp
  src/folder_swap.cpp
  src/input_guard.cpp
  src/numbers.cpp
  src/output_folder.cpp
  src/urdf_export.cpp
  src/urdf_frames.cpp
  src/ur_kinematics.cpp
  src/urdf_update.cpp
  src/xml_scan.cpp
  src/urdf_joint_graph.cpp
  src/urdf_meshes.cpp
  src/urdf_model.cpp
  src/urdf_parse.cpp
  src/urdf_visuals.cpp
)
poecal_library(poecal_io io)
# urdfdom's CMake package has no version; its pkg-config file has.
pkg_check_modules(POECAL_URDFDOM_PC QUIET urdfdom)
target_compile_definitions(poecal_io PRIVATE POECAL_URDFDOM_VERSION="${POECAL_URDFDOM_PC_VERSION}")
target_include_directories(poecal_io PRIVATE src)
target_link_libraries(poecal_io
  PUBLIC poecal::estimate
  PRIVATE nlohmann_json::nlohmann_json urdfdom::urdfdom_model PkgConfig::POECAL_TINYXML)
