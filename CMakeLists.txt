cmake_minimum_required(VERSION 3.25)
project(spectrace VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPECTRACE_BUILD_TESTS "Build the tests" ON)
option(SPECTRACE_BUILD_BENCH "Build the benchmarks" ON)

# Dependencies: Debian bookworm packages (cmake/install-deps.sh installs them).
find_package(OpenCL REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
find_package(OpenImageIO REQUIRED)  # cmake/FindOpenImageIO.cmake
find_package(OpenColorIO REQUIRED)  # cmake/FindOpenColorIO.cmake
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCMS2 REQUIRED IMPORTED_TARGET lcms2)  # Little CMS: display ICC profiles
find_package(ZLIB REQUIRED)  # CRC-32 of a PNG chunk edited after OpenImageIO wrote it

# Kernel sources and the OCIO config are embedded in the binary (cmake/EmbedFiles.cmake).
file(GLOB_RECURSE SPECTRACE_KERNEL_FILES RELATIVE ${CMAKE_SOURCE_DIR}/kernels
     CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/kernels/*.cl ${CMAKE_SOURCE_DIR}/kernels/*.h)
function(spectrace_embed output base function files)
  set(deps)
  foreach(f IN LISTS files)
    list(APPEND deps ${base}/${f})
  endforeach()
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${output} -DBASE_DIR=${base} "-DFILES=${files}" -DFUNCTION=${function}
            -P ${CMAKE_SOURCE_DIR}/cmake/EmbedFiles.cmake
    DEPENDS ${deps} ${CMAKE_SOURCE_DIR}/cmake/EmbedFiles.cmake
    COMMENT "Embedding ${function}"
    VERBATIM)
endfunction()
spectrace_embed(${CMAKE_BINARY_DIR}/generated/embedded_kernels.cpp ${CMAKE_SOURCE_DIR}/kernels
                embedded_kernel_files "${SPECTRACE_KERNEL_FILES}")
spectrace_embed(${CMAKE_BINARY_DIR}/generated/embedded_color.cpp ${CMAKE_SOURCE_DIR}/host/color
                embedded_color_files "spectrace.ocio")

# The tables of fitted colours (host/spectral/reflectance_table.h, emitter_table.h), fitted at build
# time by a generator built from the upsampling sources alone.
# (The generator writes into generated/ and does not create it: make it here, or a build of one
# target that fits the table before embedding anything fails.)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/generated)
find_package(Threads REQUIRED)
add_library(spectrace_upsampling OBJECT host/spectral/cie.cpp host/spectral/cie_tables.cpp host/spectral/rgb_upsampling.cpp
            host/spectral/sigmoid_grid.cpp)
target_include_directories(spectrace_upsampling PUBLIC ${CMAKE_SOURCE_DIR}/host)
target_compile_options(spectrace_upsampling PRIVATE -Wall -Wextra)
add_executable(spectrace_make_sigmoid_tables host/spectral/generator/make_sigmoid_tables.cpp)
target_link_libraries(spectrace_make_sigmoid_tables PRIVATE spectrace_upsampling Threads::Threads)
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/generated/sigmoid_tables_data.cpp
  COMMAND spectrace_make_sigmoid_tables ${CMAKE_BINARY_DIR}/generated/sigmoid_tables_data.cpp
  DEPENDS spectrace_make_sigmoid_tables
  COMMENT "Fitting the reflectance and emitter tables"
  VERBATIM)

add_library(spectrace_core STATIC
  host/scene/geometry_checks.cpp
  host/scene/json_reader.cpp
  host/scene/scene_loader.cpp
  host/scene/spectrum_reader.cpp
  host/scene/medium_reader.cpp
  host/scene/polarisation_reader.cpp
  host/scene/shape_reader.cpp
  host/scene/shape_bounds.cpp
  host/scene/environment_map.cpp
  host/scene/environment_reader.cpp
  host/scene/texture_reader.cpp
  host/io/scene_images.cpp
  host/scene/scene_files.cpp
  host/geometry/bvh.cpp
  host/geometry/mesh.cpp
  host/geometry/polygon_triangulation.cpp
  host/geometry/transform.cpp
  host/geometry/wide_bvh.cpp
  host/spectral/ior.cpp
  host/spectral/metals.cpp
  host/render/wavelength_lanes.cpp
  host/spectral/emitter_table.cpp
  host/spectral/planck.cpp
  host/spectral/spectrum.cpp
  host/device/devices.cpp
  host/device/device_session.cpp
  host/device/kernel_sources.cpp
  host/device/program_cache.cpp
  host/render/aov_pass.cpp
  host/render/features.cpp
  host/render/device_scene.cpp
  host/render/error_estimate.cpp
  host/render/film_sums.cpp
  host/render/device_film.cpp
  host/render/interrupt.cpp
  host/render/kernel_plan.cpp
  host/render/memory_estimate.cpp
  host/render/packed_scene.cpp
  host/render/adaptive_mask.cpp
  host/render/pass_loop.cpp
  host/render/pass_schedule.cpp
  host/render/pass_tables.cpp
  host/render/stop_rule.cpp
  host/render/merge_radius.cpp
  host/render/photon_map.cpp
  host/render/renderer.cpp
  host/render/progressive_sequence.cpp
  host/color/color_pipeline.cpp
  host/color/delta_e.cpp
  host/color/display_profile.cpp
  host/color/hue_keeping_view.cpp
  host/color/oklab.cpp
  host/io/image_output.cpp
  host/io/png_chunks.cpp
  host/util/input_file.cpp
  host/util/temporary_file.cpp
  host/app/colors.cpp
  host/app/commands.cpp
  host/app/render_command.cpp
  host/app/render_job.cpp
  host/app/render_report.cpp
  host/app/compare.cpp
  host/app/convergence.cpp
  host/app/image_export.cpp
  host/app/film_file.cpp
  ${CMAKE_BINARY_DIR}/generated/embedded_kernels.cpp
  host/spectral/reflectance_table.cpp
  $<TARGET_OBJECTS:spectrace_upsampling>
  ${CMAKE_BINARY_DIR}/generated/sigmoid_tables_data.cpp
  ${CMAKE_BINARY_DIR}/generated/embedded_color.cpp)
target_include_directories(spectrace_core PUBLIC ${CMAKE_SOURCE_DIR}/host ${CMAKE_SOURCE_DIR}/kernels)
target_compile_definitions(spectrace_core PUBLIC SPECTRACE_VERSION="${PROJECT_VERSION}")
# spectrace convergence calls tools/plot_convergence.py from the source tree.
set_source_files_properties(host/app/convergence.cpp PROPERTIES COMPILE_DEFINITIONS SPECTRACE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_options(spectrace_core PRIVATE -Wall -Wextra)
# Every pass evaluates each spectrum at 256 sets of lanes (Spectrum::at over many wavelengths):
# without errno and traps, sqrt is one instruction and the sigmoid's select needs no branch, so
# those loops vectorise. Neither flag changes a value.
set_source_files_properties(host/spectral/spectrum.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
target_link_libraries(spectrace_core PUBLIC OpenCL::OpenCL OpenImageIO::OpenImageIO OpenColorIO::OpenColorIO
                      nlohmann_json::nlohmann_json fmt::fmt tinyobjloader::tinyobjloader PkgConfig::LCMS2 ZLIB::ZLIB)

add_executable(spectrace host/app/main.cpp)
target_link_libraries(spectrace PRIVATE spectrace_core CLI11::CLI11)
install(TARGETS spectrace RUNTIME DESTINATION bin)
install(DIRECTORY scenes/ DESTINATION share/spectrace/scenes)

if(SPECTRACE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPECTRACE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
