cmake_minimum_required(VERSION 3.25)
project(poecal VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(POECAL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(POECAL_BUILD_BENCHMARKS "Build the Google Benchmark target" ON)
option(POECAL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POECAL_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang; preset fuzz)" OFF)

add_library(poecal_warnings INTERFACE)
target_compile_options(poecal_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(POECAL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(POECAL_BUILD_FUZZERS)
  # Everything is instrumented for coverage; only the fuzz binaries link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(urdfdom REQUIRED)

add_subdirectory(calib)
add_subdirectory(render)
add_subdirectory(reports)
add_subdirectory(app)

if(POECAL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(POECAL_BUILD_TESTS OR POECAL_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
