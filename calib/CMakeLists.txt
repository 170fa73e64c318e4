# The calibration libraries, one folder each, dependencies pointing one way:
# core <- estimate <- io; record stands apart (the files' records, below the
# reports).
add_subdirectory(core)
add_subdirectory(estimate)
add_subdirectory(io)
add_subdirectory(record)
