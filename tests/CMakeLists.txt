find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(punchkit_tests
  test_layer_symbol.cpp
  test_closed_forms.cpp
  test_reference_kernel.cpp
  test_kernel_table.cpp
  test_flat_punch.cpp
  test_parabolic_punch.cpp
  test_coefficient_matrices.cpp
  test_stress.cpp
  test_physical_case.cpp
  test_unilateral_flat_punch.cpp
  test_sine_map.cpp
  test_doubling.cpp
  test_cache_threads.cpp
  test_friction.cpp
  test_spectrum.cpp
  test_windowed_samples.cpp
)
target_link_libraries(punchkit_tests PRIVATE punchkit_internal GSL::gsl GTest::gtest_main)
target_compile_options(punchkit_tests PRIVATE ${PUNCHKIT_WARNINGS})
gtest_discover_tests(punchkit_tests DISCOVERY_TIMEOUT 60)

# A separate program: floating-point traps must not leak into other tests.
add_executable(punchkit_fpe_tests test_fpe.cpp)
target_link_libraries(punchkit_fpe_tests PRIVATE punchkit_internal GTest::gtest_main)
target_compile_options(punchkit_fpe_tests PRIVATE ${PUNCHKIT_WARNINGS})
gtest_discover_tests(punchkit_fpe_tests DISCOVERY_TIMEOUT 60)

# Another separate program: it installs a host's GSL handler before punchkit runs.
add_executable(punchkit_process_tests test_process_state.cpp)
target_link_libraries(punchkit_process_tests PRIVATE punchkit_internal GSL::gsl GTest::gtest_main)
target_compile_options(punchkit_process_tests PRIVATE ${PUNCHKIT_WARNINGS})
gtest_discover_tests(punchkit_process_tests DISCOVERY_TIMEOUT 60)

if(PUNCHKIT_BUILD_APPS)
  add_executable(punchkit_cli_tests test_cli.cpp test_cli_reliability.cpp test_cli_friction.cpp test_cli_spectrum.cpp)
  target_link_libraries(punchkit_cli_tests PRIVATE GTest::gtest_main)
  target_compile_definitions(punchkit_cli_tests PRIVATE PUNCHKIT_CLI="$<TARGET_FILE:punchkit_cli>"
                             PUNCHKIT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(punchkit_cli_tests punchkit_cli)
  target_compile_options(punchkit_cli_tests PRIVATE ${PUNCHKIT_WARNINGS})
  gtest_discover_tests(punchkit_cli_tests DISCOVERY_TIMEOUT 60)
  add_executable(punchkit_app_tests test_case_file.cpp)
  target_link_libraries(punchkit_app_tests PRIVATE punchkit_app GTest::gtest_main)
  target_compile_options(punchkit_app_tests PRIVATE ${PUNCHKIT_WARNINGS})
  gtest_discover_tests(punchkit_app_tests DISCOVERY_TIMEOUT 60)
endif()

# The installed package works for a user's project: install to a scratch prefix, build
# examples/ against it with find_package(punchkit), run it.
add_test(NAME InstalledPackageExample
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_BINARY_DIR}/install-test
    -P ${CMAKE_SOURCE_DIR}/tests/install_example.cmake)
set_tests_properties(InstalledPackageExample PROPERTIES TIMEOUT 300)
