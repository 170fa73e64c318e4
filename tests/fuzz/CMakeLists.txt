# Fuzz targets, one per reader. poecal_add_fuzzer(NAME SOURCE LIBS...) makes
#  - with POECAL_BUILD_FUZZERS (preset `asan`, clang++-14): the libFuzzer binary
#    NAME, run by run_fuzzers.sh on corpus/NAME;
#  - always: the test fuzz_replay_NAME, which feeds corpus/NAME and
#    regressions/NAME through the same function once.
# A new reader gets a NAME.cpp with LLVMFuzzerTestOneInput, a line below and a
# seed folder corpus/NAME.
set(POECAL_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_custom_target(fuzzers)

function(poecal_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
  if(POECAL_BUILD_FUZZERS)
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} poecal_warnings)
    target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers ${name})
  endif()
  if(POECAL_BUILD_TESTS)
    add_executable(replay_${name} ${ARG_SOURCES} ${POECAL_FUZZ_DIR}/replay_main.cpp)
    target_link_libraries(replay_${name} PRIVATE ${ARG_LIBS} poecal_warnings)
    target_compile_definitions(replay_${name} PRIVATE ${ARG_DEFINITIONS})
    add_test(NAME fuzz_replay_${name}
             COMMAND replay_${name} ${POECAL_FUZZ_DIR}/corpus/${name} ${POECAL_FUZZ_DIR}/regressions/${name})
  endif()
endfunction()

poecal_add_fuzzer(fuzz_measurements SOURCES fuzz_measurements.cpp LIBS poecal::io)
poecal_add_fuzzer(fuzz_pose_rows SOURCES fuzz_measurement_rows.cpp LIBS poecal::io
  DEFINITIONS "POECAL_FUZZ_HEADER=\"q1,q2,q3,q4,q5,q6,x,y,z,qw,qx,qy,qz\"")
poecal_add_fuzzer(fuzz_smr3_rows SOURCES fuzz_measurement_rows.cpp LIBS poecal::io
  DEFINITIONS "POECAL_FUZZ_HEADER=\"q1,q2,q3,q4,q5,q6,t1x,t1y,t1z,t2x,t2y,t2z,t3x,t3y,t3z\"")
poecal_add_fuzzer(fuzz_point_rows SOURCES fuzz_measurement_rows.cpp LIBS poecal::io
  DEFINITIONS "POECAL_FUZZ_HEADER=\"q1,q2,q3,q4,q5,q6,x,y,z\"")
poecal_add_fuzzer(fuzz_model_json SOURCES fuzz_model_json.cpp LIBS poecal::io)
poecal_add_fuzzer(fuzz_noise SOURCES fuzz_noise.cpp LIBS poecal::pipeline)
poecal_add_fuzzer(fuzz_joints SOURCES fuzz_joints.cpp LIBS poecal::io)
poecal_add_fuzzer(fuzz_urdf SOURCES fuzz_urdf.cpp LIBS poecal::io)
poecal_add_fuzzer(fuzz_urdf_update SOURCES fuzz_urdf_update.cpp LIBS poecal::io)
poecal_add_fuzzer(fuzz_ur_kinematics SOURCES fuzz_ur_kinematics.cpp LIBS poecal::io)
