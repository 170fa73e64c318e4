# The workflow library and the `poecal` executable on top of it.
add_subdirectory(pipeline)
add_subdirectory(cli)
