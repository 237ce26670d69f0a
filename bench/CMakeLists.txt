find_package(benchmark REQUIRED)
add_executable(bench_kernel bench_kernel.cpp)
target_link_libraries(bench_kernel PRIVATE punchkit benchmark::benchmark)
