find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

add_executable(spectrace_tests
  test_support.cpp
  probe_scene.cpp
  test_bsdf.cpp
  test_cie.cpp
  test_cli.cpp
  test_color.cpp
  test_compare.cpp
  test_dielectric.cpp
  test_features.cpp
  test_fuzz.cpp
  test_geometry.cpp
  test_kernel_shading.cpp
  test_light.cpp
  test_path.cpp
  test_planck.cpp
  test_render.cpp
  test_rgb_upsampling.cpp
  test_scale.cpp
  test_scattering.cpp
  test_sampling.cpp
  test_robustness.cpp
  test_scene_errors.cpp
  test_stability.cpp
  test_packets.cpp
  test_error_estimate.cpp
  test_outputs.cpp
  test_rainbow.cpp
  test_diamond.cpp
  test_caustic.cpp
  test_distributed.cpp)
target_link_libraries(spectrace_tests PRIVATE spectrace_core GTest::gtest GTest::gtest_main)
add_dependencies(spectrace_tests spectrace)
target_compile_definitions(spectrace_tests PRIVATE
  SPECTRACE_BINARY="$<TARGET_FILE:spectrace>"
  SPECTRACE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SPECTRACE_TEST_CACHE_DIR="${CMAKE_BINARY_DIR}/kernel-cache"
  SPECTRACE_TEST_TMP_DIR="${CMAKE_BINARY_DIR}/test-tmp")

# Kernel caches stay inside the build folder; $OCIO is cleared so the embedded config is tested.
set(test_env "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache;SPECTRACE_CACHE_DIR=${CMAKE_BINARY_DIR}/kernel-cache;OCIO=")
gtest_discover_tests(spectrace_tests PROPERTIES ENVIRONMENT "${test_env}" DISCOVERY_TIMEOUT 60)

# A one-node Slurm cluster on loopback runs a split render and its merge (skipped, exit 77,
# without slurm-wlm and munge; cmake/install-deps.sh installs them).
add_test(NAME slurm_loopback
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm/loopback.sh $<TARGET_FILE:spectrace> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/slurm-loopback)
set_tests_properties(slurm_loopback PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400 ENVIRONMENT "${test_env}")

find_program(OCIOCHECK ociocheck REQUIRED)
add_test(NAME ocio_config_validates
         COMMAND ${CMAKE_COMMAND} -DOCIOCHECK=${OCIOCHECK} -DCONFIG=${CMAKE_SOURCE_DIR}/host/color/spectrace.ocio
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_ociocheck.cmake)

# libFuzzer on the scene loader and the OBJ reader, for 60 s, where clang is installed.
find_program(CLANGXX clang++)
if(CLANGXX)
  add_test(NAME fuzz_loaders_libfuzzer
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_libfuzzer.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz 60)
  set_tests_properties(fuzz_loaders_libfuzzer PROPERTIES TIMEOUT 900 COST 10000)
endif()
