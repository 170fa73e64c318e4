# poecal_bench: Google Benchmark timings of the calibration library (never run
# by ctest). Run: build/release/tests/bench/poecal_bench --benchmark_min_time=0.2
# tests/bench/process_bench.sh times the real `poecal calibrate` process.
find_package(benchmark REQUIRED)

add_executable(poecal_bench bench_calib.cpp)
target_link_libraries(poecal_bench PRIVATE poecal::calib benchmark::benchmark poecal_warnings)
