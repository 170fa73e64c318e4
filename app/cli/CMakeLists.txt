# The `poecal` executable: parses each option once into the pipeline's typed
# options, calls the pipeline and prints what it did.
add_executable(poecal
  main.cpp
  calibrate_command.cpp
  cli_options.cpp
  compare_command.cpp
  compensate_command.cpp
  demo_command.cpp
  export_command.cpp
  fk_command.cpp
  plan_command.cpp
  progress.cpp
  render_command.cpp
  report_command.cpp
  simulate_command.cpp
)
target_link_libraries(poecal PRIVATE poecal::pipeline CLI11::CLI11 fmt::fmt poecal_warnings)
# build/release/app/poecal, as the README's commands run it.
set_target_properties(poecal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
# CLI11 is header-only and compiles its whole implementation in every file that
# includes it: the command files build as two translation units, one per core.
set_target_properties(poecal PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
