# poecal::pipeline: the workflow as a library. Each command's logic on typed
# options (calibrate, demo, simulate, fk, render, report, compare, compensate,
# plan, export), writing staged output folders, so that every command can be
# called and tested from C++; the records of its results; the figures.

# The demo data is compiled in, so `poecal demo` runs from any folder.
set(POECAL_DEMO_DIR ${PROJECT_SOURCE_DIR}/assets/demo)
file(READ ${POECAL_DEMO_DIR}/ur5_calibration.csv POECAL_DEMO_CALIBRATION)
file(READ ${POECAL_DEMO_DIR}/ur5_verification.csv POECAL_DEMO_VERIFICATION)
file(READ ${POECAL_DEMO_DIR}/ur5_actual.json POECAL_DEMO_ACTUAL)
configure_file(src/demo_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/demo_data.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${POECAL_DEMO_DIR}/ur5_calibration.csv ${POECAL_DEMO_DIR}/ur5_verification.csv ${POECAL_DEMO_DIR}/ur5_actual.json)

add_library(poecal_pipeline
  src/calibrate.cpp
  src/compare.cpp
  src/compare_record.cpp
  src/comparison.cpp
  src/compliance_request.cpp
  src/compensate.cpp
  src/cross_validation.cpp
  src/demo.cpp
  src/error_field.cpp
  src/error_field_data.cpp
  src/export_model.cpp
  src/figures.cpp
  src/fk.cpp
  src/option_values.cpp
  src/plan.cpp
  src/read_options.cpp
  src/label.cpp
  src/render_robots.cpp
  src/report.cpp
  src/result_record.cpp
  src/robot_source.cpp
  src/simulate.cpp
  src/version.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/demo_data.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp
)
# The commit is read at every build; the file changes only when it does.
add_custom_target(poecal_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp
  COMMENT "Reading the git commit")
poecal_library(poecal_pipeline pipeline)
target_include_directories(poecal_pipeline PRIVATE src)
target_link_libraries(poecal_pipeline
  PUBLIC poecal::io poecal::record poecal::render poecal::reports
  PRIVATE poecal::image fmt::fmt)
add_dependencies(poecal_pipeline poecal_git_commit)
target_compile_definitions(poecal_pipeline PRIVATE POECAL_VERSION="${PROJECT_VERSION}")
