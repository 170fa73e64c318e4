# The JSON Schemas of result.json and compare.json (docs/schema) against what
# the poecal executable writes in a matrix of runs. Debian's python3 runs it,
# with the python3-jsonschema package: the test fails, naming the package,
# without it.
set(POECAL_SCHEMA_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 with jsonschema >= 4.0 for the schema test")

add_test(NAME Schema.ValidateOutputs
  COMMAND ${POECAL_SCHEMA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/validate_outputs.py
          $<TARGET_FILE:poecal> ${PROJECT_SOURCE_DIR}/docs/schema ${CMAKE_CURRENT_BINARY_DIR}/outputs)
set_tests_properties(Schema.ValidateOutputs PROPERTIES TIMEOUT 300)
