# OpenBLAS (spectral/detail/openblas.cpp): the solvers' dense LU of large systems by LAPACK, the sine-mapped fine-grid
# products by dgemm and the sine-mapped parabolic least squares by dgels (optional symbol), when found,
# loaded at run time on first use (dlopen; loading OpenBLAS costs ~7 ms of CPU, which small solves and
# `punchkit kernel` should not pay), else Eigen::PartialPivLU. Debian's OpenMP build of OpenBLAS
# (libopenblas-openmp-dev) comes first: it runs on the program's OpenMP runtime, so omp_set_num_threads
# (the sweep's one thread per case), OMP_NUM_THREADS and OMP_WAIT_POLICY apply to it as to punchkit's loops.
option(PUNCHKIT_USE_LAPACK "Dense LU of large systems by LAPACK (OpenBLAS) when found; OFF: Eigen only" ON)
set(PUNCHKIT_LAPACK_RUNTIME "")
if(PUNCHKIT_USE_LAPACK)
  find_library(PUNCHKIT_OPENBLAS_LIBRARY NAMES openblas
    HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-openmp NO_DEFAULT_PATH)
  if(NOT PUNCHKIT_OPENBLAS_LIBRARY)
    find_library(PUNCHKIT_OPENBLAS_LIBRARY NAMES openblas)
  endif()
  if(PUNCHKIT_OPENBLAS_LIBRARY)
    include(CheckCXXSourceCompiles)
    set(CMAKE_REQUIRED_LIBRARIES ${PUNCHKIT_OPENBLAS_LIBRARY})
    check_cxx_source_compiles([=[
      extern "C" void dgemm_(const char*, const char*, const int*, const int*, const int*, const double*,
                             const double*, const int*, const double*, const int*, const double*, double*, const int*,
                             unsigned long, unsigned long);
      extern "C" void dgetrf_(const int*, const int*, double*, const int*, int*, int*);
      extern "C" void dgetrs_(const char*, const int*, const int*, const double*, const int*, const int*, double*,
                              const int*, int*, unsigned long);
      extern "C" void dgecon_(const char*, const int*, const double*, const int*, const double*, double*,
                              double*, int*, int*, unsigned long);
      int main() { int n = 1, p = 0, info = 0; double a = 1; dgetrf_(&n, &n, &a, &n, &p, &info);
                   dgetrs_("N", &n, &n, &a, &n, &p, &a, &n, &info, 1); dgecon_("1", &n, &a, &n, &a, &a, &a, &p, &info, 1);
                   dgemm_("T", "N", &n, &n, &n, &a, &a, &n, &a, &n, &a, &a, &n, 1, 1); return info; }
    ]=] PUNCHKIT_OPENBLAS_HAS_LAPACK)
    unset(CMAKE_REQUIRED_LIBRARIES)
    if(PUNCHKIT_OPENBLAS_HAS_LAPACK)
      # dlopen the library itself (its SONAME file), not the development symlink
      get_filename_component(PUNCHKIT_LAPACK_RUNTIME "${PUNCHKIT_OPENBLAS_LIBRARY}" REALPATH)
    endif()
  endif()
endif()
if(PUNCHKIT_LAPACK_RUNTIME)
  message(STATUS "punchkit: LAPACK and BLAS from ${PUNCHKIT_LAPACK_RUNTIME} (loaded on first use), Eigen below")
  set_source_files_properties(spectral/detail/openblas.cpp PROPERTIES
    COMPILE_DEFINITIONS "PUNCHKIT_LAPACK_LIBRARY_PATH=\"${PUNCHKIT_LAPACK_RUNTIME}\"")
  target_link_libraries(punchkit PRIVATE ${CMAKE_DL_LIBS})
else()
  message(STATUS "punchkit dense LU: Eigen::PartialPivLU (no LAPACK found or PUNCHKIT_USE_LAPACK=OFF)")
endif()
