include(GoogleTest)

# poecal_add_test(NAME SOURCES... LIBS libs...): one GoogleTest executable, its
# cases registered with ctest one by one. POECAL_TEST_DATA_DIR is tests/data:
# the real robots' descriptions and measurements, each folder with its licence
# and a SOURCE.md.

function(poecal_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock Eigen3::Eigen fmt::fmt poecal_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  # GoogleTest and Eigen are most of what a test file parses: once per suite.
  target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <gmock/gmock.h> <Eigen/Core> <fmt/format.h>)
  target_compile_definitions(${name} PRIVATE
    POECAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    POECAL_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(estimate)
add_subdirectory(io)
add_subdirectory(record)
add_subdirectory(image)
add_subdirectory(render)
add_subdirectory(reports)
add_subdirectory(pipeline)
add_subdirectory(cli)
add_subdirectory(architecture)
add_subdirectory(docs)
add_subdirectory(schema)
if(POECAL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
