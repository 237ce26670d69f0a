cmake_minimum_required(VERSION 3.25)
project(punchkit VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Spectral methods for rigid punches moving over a viscoelastic layer")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(PUNCHKIT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PUNCHKIT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PUNCHKIT_BUILD_APPS "Build the punchkit command-line program" ON)
option(PUNCHKIT_BUILD_FUZZERS "Build the libFuzzer target (clang)" OFF)
option(PUNCHKIT_WERROR "Treat warnings as errors (CI)" OFF)
# The warning set every punchkit target builds clean under (CI builds with PUNCHKIT_WERROR=ON).
set(PUNCHKIT_WARNINGS -Wall -Wextra -Wshadow)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12's -Wrestrict reports std::string's own operator+(const char*, string&&) once inlined
  # (GCC bug 105329, fixed in GCC 13): a false positive in the standard library, not in punchkit.
  list(APPEND PUNCHKIT_WARNINGS -Wno-restrict)
endif()
if(PUNCHKIT_WERROR)
  list(APPEND PUNCHKIT_WARNINGS -Werror)
endif()
option(PUNCHKIT_BUILD_PYTHON "Build the Python module punchkit (needs pybind11, Python 3 and NumPy; skipped if absent)" ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
# FFTW's long double library: the thin elastic layer's extended-precision path (extended_elastic_table.hpp); Debian's
# libfftw3-dev ships it. Without it that path is off (long_double_is_extended() is false) and the double one is used.
pkg_check_modules(FFTW3L IMPORTED_TARGET fftw3l)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # configuration files
find_package(OpenMP REQUIRED)  # Eigen's dense LU and punchkit's kernel sampling run in parallel

include(GNUInstallDirs)

# One library; the data flow parameters -> kernel -> bases -> assembly -> solvers (README, "Layout"):
#   spectral/core      parameters, schemes, errors          spectral/kernel    layer symbol, FFT kernel tables
#   spectral/bases     Chebyshev, mapped variable, rules    spectral/assembly  collocation and coefficient matrices
#   quadrature/        the independent GSL reference path   solvers/           flat and parabolic punch solvers
# Public headers (installed): */include/punchkit; the rest are building blocks or private.
add_library(punchkit
  spectral/core/errors.cpp
  spectral/core/parameters.cpp
  spectral/core/memory.cpp
  spectral/core/schemes.cpp
  spectral/detail/threading.cpp
  spectral/detail/gsl_calls.cpp
  spectral/detail/openblas.cpp
  spectral/detail/fast_dct.cpp
  spectral/kernel/layer_symbol.cpp
  spectral/kernel/closed_forms.cpp
  spectral/kernel/elastic_table.cpp
  spectral/kernel/extended_elastic_table.cpp
  spectral/kernel/extended_viscous_table.cpp
  spectral/kernel/extended_grid.cpp
  spectral/kernel/viscous_table.cpp
  spectral/kernel/kernel_table.cpp
  spectral/kernel/kernel_spectrum.cpp
  spectral/bases/gauss_rules.cpp
  spectral/bases/centrosymmetric_matrix.cpp
  spectral/bases/chebyshev.cpp
  spectral/bases/edge_map.cpp
  spectral/bases/legendre.cpp
  spectral/bases/lobatto_grid.cpp
  spectral/bases/mapped_log_matrix.cpp
  spectral/bases/mapped_derivative_rows.cpp
  spectral/bases/mapped_window_rows.cpp
  spectral/bases/series.cpp
  spectral/bases/windowed_log.cpp
  spectral/assembly/collocation_matrix.cpp
  spectral/assembly/extended_flat_matrix.cpp
  spectral/assembly/extended_parabolic_system.cpp
  spectral/assembly/coefficient_matrices.cpp
  spectral/assembly/parabolic_system.cpp
  spectral/assembly/windowed_samples.cpp
  quadrature/src/reference_kernel.cpp
  quadrature/src/adaptive_coefficients.cpp
  solvers/src/flat_punch.cpp
  solvers/src/scheme_policy.cpp
  solvers/src/parabolic_punch.cpp
  solvers/src/parabolic_orthogonal.cpp
  solvers/src/parabolic_mapped.cpp
  solvers/src/physical_case.cpp
  solvers/src/material.cpp
  solvers/src/root_finding.cpp
  solvers/src/unilateral_flat_punch.cpp
  solvers/src/dense_lu.cpp
  solvers/src/least_squares.cpp
  solvers/src/gmres.cpp
)
add_library(punchkit::punchkit ALIAS punchkit)
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/punchkit/version.hpp @ONLY)
target_include_directories(punchkit PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/spectral/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/quadrature/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/solvers/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The building blocks (spectral/kernel, bases, assembly; solvers/src) are not installed: they are included
# as "spectral/bases/chebyshev.hpp" etc. by the library itself and, through punchkit_internal, by the
# program, the tests and the benchmarks.
target_include_directories(punchkit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_library(punchkit_internal INTERFACE)
target_include_directories(punchkit_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(punchkit_internal INTERFACE punchkit Eigen3::Eigen PkgConfig::FFTW3)
# Public headers use the standard library only: Eigen, FFTW and GSL are private (link-only for the static library).
target_link_libraries(punchkit PUBLIC OpenMP::OpenMP_CXX PRIVATE Eigen3::Eigen PkgConfig::FFTW3 GSL::gsl Threads::Threads)
if(FFTW3L_FOUND)
  target_link_libraries(punchkit PRIVATE PkgConfig::FFTW3L)
  target_compile_definitions(punchkit PRIVATE PUNCHKIT_HAVE_FFTW3L=1)
  target_compile_definitions(punchkit_internal INTERFACE PUNCHKIT_HAVE_FFTW3L=1)
else()
  target_compile_definitions(punchkit PRIVATE PUNCHKIT_HAVE_FFTW3L=0)
  target_compile_definitions(punchkit_internal INTERFACE PUNCHKIT_HAVE_FFTW3L=0)
endif()
target_compile_options(punchkit PRIVATE ${PUNCHKIT_WARNINGS})
include(cmake/dense_lu.cmake)  # LAPACK (OpenBLAS) for the solvers' dense LU when found
# Opt-in: code for the building machine's CPU (AVX2/AVX-512 in Eigen). PUBLIC: the tests, benchmarks and the
# program pass Eigen types to the building blocks, so their alignment must agree. Not portable.
option(PUNCHKIT_NATIVE "Compile for this machine's CPU (-march=native); the result runs only on such CPUs" OFF)
if(PUNCHKIT_NATIVE)
  target_compile_options(punchkit PUBLIC -march=native)
endif()

if(PUNCHKIT_BUILD_APPS OR PUNCHKIT_BUILD_FUZZERS)
  find_package(CLI11 CONFIG REQUIRED)
  # The commands as a library: the program's main and the fuzz target share it.
  add_library(punchkit_app STATIC apps/cli.cpp apps/json_writer.cpp apps/output.cpp apps/kernel_command.cpp
    apps/reproduce_command.cpp apps/rectangular_command.cpp apps/parabolic_command.cpp
    apps/bench_report_command.cpp apps/solve_command.cpp apps/sweep_command.cpp apps/plot.cpp apps/files.cpp apps/case_file.cpp apps/material_file.cpp)
  target_link_libraries(punchkit_app PUBLIC punchkit_internal CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(punchkit_app PRIVATE ${PUNCHKIT_WARNINGS})
  add_executable(punchkit_cli apps/main.cpp apps/wait_policy.cpp)
  target_compile_options(punchkit_cli PRIVATE ${PUNCHKIT_WARNINGS})
  set_target_properties(punchkit_cli PROPERTIES OUTPUT_NAME punchkit)
  target_link_libraries(punchkit_cli PRIVATE punchkit_app)
endif()

if(PUNCHKIT_BUILD_FUZZERS)
  add_executable(cli_fuzzer fuzz/cli_fuzzer.cpp)
  target_link_libraries(cli_fuzzer PRIVATE punchkit_app)
  target_compile_options(cli_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(cli_fuzzer PRIVATE -fsanitize=fuzzer)
  add_executable(config_fuzzer fuzz/config_fuzzer.cpp)
  target_link_libraries(config_fuzzer PRIVATE punchkit_app)
  target_compile_options(config_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(config_fuzzer PRIVATE -fsanitize=fuzzer)
endif()

if(PUNCHKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(PUNCHKIT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(PUNCHKIT_BUILD_PYTHON)
  add_subdirectory(python)  # skipped there, with a message, when pybind11 or NumPy is missing
endif()

# ---- install and package export: find_package(punchkit) gives punchkit::punchkit
include(CMakePackageConfigHelpers)
install(TARGETS punchkit EXPORT punchkitTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(dir spectral quadrature solvers)
  install(DIRECTORY ${dir}/include/punchkit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/punchkit/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/punchkit)
install(EXPORT punchkitTargets NAMESPACE punchkit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/punchkit)
configure_package_config_file(cmake/punchkitConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/punchkitConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/punchkit)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/punchkitConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/punchkitConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/punchkitConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/punchkit)
if(PUNCHKIT_BUILD_APPS)
  install(TARGETS punchkit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
