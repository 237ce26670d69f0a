find_package(benchmark REQUIRED)
# One Google Benchmark program per subject: kernel evaluation, assembly and solves (run time against error),
# OpenMP thresholds, retardation spectra, GMRES against the dense LU, whole sweeps.
foreach(b bench_kernel bench_assembly bench_parallel bench_spectrum bench_iterative bench_sweep)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE punchkit_internal benchmark::benchmark)
  target_compile_options(${b} PRIVATE ${PUNCHKIT_WARNINGS})
endforeach()
