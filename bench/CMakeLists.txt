find_package(benchmark REQUIRED)
add_executable(bench_kernel bench_kernel.cpp)
target_link_libraries(bench_kernel PRIVATE punchkit benchmark::benchmark)
add_executable(bench_assembly bench_assembly.cpp)
target_link_libraries(bench_assembly PRIVATE punchkit benchmark::benchmark)
target_include_directories(bench_assembly PRIVATE ${PROJECT_SOURCE_DIR}/solvers/src)  # dense_lu.hpp
add_executable(bench_parallel bench_parallel.cpp)
target_link_libraries(bench_parallel PRIVATE punchkit benchmark::benchmark)
