find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Tests come in four tiers, one folder and one executable each; a test's folder is its CTest label:
#   unit         one function or class against analytic values or its definition (host code, and
#                device functions through probes): `ctest --test-dir build -L unit -j2`, under 30 s,
#                the command to run after a change
#   kernel       whole renders through the kernels, compared exactly or with analytic images
#   statistical  Monte Carlo estimates compared within their variance (seeds, chi-square, calibration)
#   system       the spectrace program as a user runs it: the command line, files, signals, shards,
#                a Slurm cluster on loopback, fuzzing
# and timed/, wall-clock assertions (labelled system), which run alone (RUN_SERIAL).
add_library(spectrace_test_support STATIC support/test_support.cpp support/probe_scene.cpp support/polarisation_scenes.cpp)
target_include_directories(spectrace_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(spectrace_test_support PUBLIC spectrace_core GTest::gtest)
target_compile_definitions(spectrace_test_support PUBLIC
  SPECTRACE_BINARY="$<TARGET_FILE:spectrace>"
  SPECTRACE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SPECTRACE_TEST_CACHE_DIR="${CMAKE_BINARY_DIR}/kernel-cache"
  SPECTRACE_TEST_TMP_DIR="${CMAKE_BINARY_DIR}/test-tmp"
  SPECTRACE_TEST_REFERENCE_DIR="${CMAKE_BINARY_DIR}/test-references")

# Kernel caches stay inside the build folder; $OCIO is cleared so the embedded config is tested.
set(test_env "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache;SPECTRACE_CACHE_DIR=${CMAKE_BINARY_DIR}/kernel-cache;OCIO=")

# One executable of every test_*.cpp in `folder`, its tests labelled `label`.
function(spectrace_test_tier folder label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cpp)
  add_executable(spectrace_${folder}_tests ${sources})
  target_link_libraries(spectrace_${folder}_tests PRIVATE spectrace_test_support GTest::gtest_main)
  add_dependencies(spectrace_${folder}_tests spectrace)
  gtest_discover_tests(spectrace_${folder}_tests PROPERTIES ENVIRONMENT "${test_env}" LABELS ${label} ${ARGN}
                       DISCOVERY_TIMEOUT 60)
endfunction()
spectrace_test_tier(unit unit)
spectrace_test_tier(kernel kernel)
spectrace_test_tier(statistical statistical)
spectrace_test_tier(system system)
spectrace_test_tier(timed system RUN_SERIAL TRUE)

# A one-node Slurm cluster on loopback runs a split render and its merge (skipped, exit 77,
# without slurm-wlm and munge; cmake/install-deps.sh installs them).
add_test(NAME slurm_loopback
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm/loopback.sh $<TARGET_FILE:spectrace> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/slurm-loopback)
set_tests_properties(slurm_loopback PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400 ENVIRONMENT "${test_env}" LABELS system)

find_program(OCIOCHECK ociocheck REQUIRED)
# The config as `spectrace colors --write-config` writes it, with its LUT files.
add_test(NAME ocio_config_validates
         COMMAND ${CMAKE_COMMAND} -DOCIOCHECK=${OCIOCHECK} -DSPECTRACE=$<TARGET_FILE:spectrace>
                 -DDIR=${CMAKE_BINARY_DIR}/test-tmp/ociocheck -P ${CMAKE_CURRENT_SOURCE_DIR}/run_ociocheck.cmake)
set_tests_properties(ocio_config_validates PROPERTIES LABELS unit)

# libFuzzer on the scene loader and the OBJ reader, for 60 s, where clang is installed.
find_program(CLANGXX clang++)
if(CLANGXX)
  add_test(NAME fuzz_loaders_libfuzzer
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_libfuzzer.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz 60)
  set_tests_properties(fuzz_loaders_libfuzzer PROPERTIES TIMEOUT 900 COST 10000 LABELS system)
endif()
