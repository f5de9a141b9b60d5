find_package(benchmark CONFIG REQUIRED)
add_executable(spectrace_bench bench_main.cpp)
target_link_libraries(spectrace_bench PRIVATE spectrace_core benchmark::benchmark)
add_dependencies(spectrace_bench spectrace)
target_compile_definitions(spectrace_bench PRIVATE SPECTRACE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           SPECTRACE_BINARY="$<TARGET_FILE:spectrace>")
