# poecal_bench: Google Benchmark timings of the calibration library (never run
# by ctest). Run: build/release/tests/bench/poecal_bench --benchmark_min_time=0.2
# tests/bench/process_bench.sh times the real `poecal calibrate` process.
find_package(benchmark REQUIRED)

# The heap counters replace malloc in the bench binary, which valgrind cannot
# run: turn them off for a callgrind build.
option(POECAL_BENCH_COUNT_HEAP "Count heap use in poecal_bench (replaces malloc; off for valgrind)" ON)

add_executable(poecal_bench bench_calib.cpp bench_workflow.cpp bench_error_field.cpp)
target_link_libraries(poecal_bench PRIVATE poecal::pipeline benchmark::benchmark poecal_warnings)
target_compile_definitions(poecal_bench PRIVATE POECAL_BENCH_COUNT_HEAP=$<BOOL:${POECAL_BENCH_COUNT_HEAP}>)

# The paper's Calibration I and II as printed figures: build/release/tests/bench/paper_protocol [trials]
add_executable(paper_protocol paper_protocol.cpp)
target_link_libraries(paper_protocol PRIVATE poecal::io poecal_warnings)
