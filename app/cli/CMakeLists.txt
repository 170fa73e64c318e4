# The demo data is compiled in, so `poecal demo` runs from any folder.
set(POECAL_DEMO_DIR ${PROJECT_SOURCE_DIR}/assets/demo)
file(READ ${POECAL_DEMO_DIR}/ur5_calibration.csv POECAL_DEMO_CALIBRATION)
file(READ ${POECAL_DEMO_DIR}/ur5_verification.csv POECAL_DEMO_VERIFICATION)
file(READ ${POECAL_DEMO_DIR}/ur5_actual.json POECAL_DEMO_ACTUAL)
configure_file(demo_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/demo_data.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${POECAL_DEMO_DIR}/ur5_calibration.csv ${POECAL_DEMO_DIR}/ur5_verification.csv ${POECAL_DEMO_DIR}/ur5_actual.json)

add_executable(poecal
  main.cpp
  calibrate_command.cpp
  compare_command.cpp
  compensate_command.cpp
  plan_command.cpp
  sigma_option.cpp
  noise_option.cpp
  study_progress.cpp
  reference_option.cpp
  demo_command.cpp
  export_command.cpp
  simulate_command.cpp
  output.cpp
  input_guard.cpp
  output_folder.cpp
  calibration_figures.cpp
  render_command.cpp
  robot_option.cpp
  report_command.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/demo_data.cpp)
target_include_directories(poecal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(poecal PRIVATE poecal::pipeline CLI11::CLI11 fmt::fmt poecal_warnings)
set_target_properties(poecal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)  # build/release/app/poecal
