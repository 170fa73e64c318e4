# Calibrates poecal's demo data set from C++ against an installed poecal:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/prefix && cmake --build build && build/calibrate_from_cpp
cmake_minimum_required(VERSION 3.25)
project(calibrate_from_cpp LANGUAGES CXX)

find_package(poecal 0.1 REQUIRED)

add_executable(calibrate_from_cpp main.cpp)
target_compile_features(calibrate_from_cpp PRIVATE cxx_std_20)
target_link_libraries(calibrate_from_cpp PRIVATE poecal::pipeline)
# The installed meshes (meshes/) and demo files (demo/ur5_calibration.csv, ...).
target_compile_definitions(calibrate_from_cpp PRIVATE POECAL_DATA_DIR="${poecal_DATA_DIR}")
