# The libFuzzer target (tests/fuzz/fuzz_loaders.cpp), built with clang on its own: libFuzzer and
# the sanitizers need clang, and the loader needs none of OpenCL, OpenImageIO or OpenColorIO. The
# main build runs it for a bounded time as the test fuzz_loaders_libfuzzer when clang is there.
cmake_minimum_required(VERSION 3.25)
project(spectrace_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
set(top ${CMAKE_CURRENT_SOURCE_DIR}/../..)
file(GLOB loader_sources ${top}/host/scene/*.cpp ${top}/host/geometry/*.cpp ${top}/host/spectral/*.cpp)
# The reflectance and emitter tables are fitted by the main build (generated code); the loader
# turns no texture or map into coefficients.
list(FILTER loader_sources EXCLUDE REGEX "reflectance_table|emitter_table")
add_executable(spectrace_fuzz fuzz_loaders.cpp ${loader_sources} ${top}/host/util/input_file.cpp)
target_include_directories(spectrace_fuzz PRIVATE ${top}/host ${top}/kernels)
target_compile_options(spectrace_fuzz PRIVATE -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(spectrace_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(spectrace_fuzz PRIVATE nlohmann_json::nlohmann_json fmt::fmt tinyobjloader::tinyobjloader)
