# The Python package punchkit (issue 19): the pybind11 module punchkit.punchkit_core (python/src/module.cpp, the only
# binding C++) and the pure-Python layer python/punchkit/__init__.py (sweep on a Dask cluster), built into
# ${CMAKE_BINARY_DIR}/python/punchkit so that PYTHONPATH=build/python python3 -c "import punchkit" works.
# Skipped with a message when Python 3 (interpreter, headers, NumPy) or Debian's pybind11 is missing.

# A sanitized library (scripts/sanitize.sh, tsan.sh, fuzz.sh) cannot be loaded into an uninstrumented python3.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "punchkit: Python bindings skipped (sanitizer flags in CMAKE_CXX_FLAGS: python3 cannot load the module)")
  return()
endif()

# Debian's interpreter first (its python3-numpy, python3-distributed): a python3 earlier on PATH (pyenv, a venv)
# may lack them. -DPython3_EXECUTABLE=... chooses another one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python3_FOUND)
  message(STATUS "punchkit: Python bindings skipped (Python 3 with headers and NumPy not found: apt-get install python3-dev python3-numpy)")
  return()
endif()
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND)
  message(STATUS "punchkit: Python bindings skipped (pybind11 not found: apt-get install pybind11-dev)")
  return()
endif()
message(STATUS "punchkit: Python bindings for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

set(PUNCHKIT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/punchkit)
pybind11_add_module(punchkit_python MODULE src/module.cpp)
set_target_properties(punchkit_python PROPERTIES OUTPUT_NAME punchkit_core LIBRARY_OUTPUT_DIRECTORY ${PUNCHKIT_PYTHON_DIR})
target_link_libraries(punchkit_python PRIVATE punchkit)
target_compile_options(punchkit_python PRIVATE -Wall -Wextra)
# The pure-Python layer: copied into the package folder at build time (edits reach the build tree).
add_custom_command(OUTPUT ${PUNCHKIT_PYTHON_DIR}/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/punchkit/__init__.py ${PUNCHKIT_PYTHON_DIR}/__init__.py
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/punchkit/__init__.py)
add_custom_target(punchkit_python_files ALL DEPENDS ${PUNCHKIT_PYTHON_DIR}/__init__.py)
add_dependencies(punchkit_python punchkit_python_files)

# cmake --install: into PREFIX/lib/python3/dist-packages (Debian's layout for /usr; with another prefix add
# that directory to PYTHONPATH, or choose it with -DPUNCHKIT_PYTHON_INSTALL_DIR=relative/path).
set(PUNCHKIT_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING "Python package directory (relative to the prefix)")
install(TARGETS punchkit_python LIBRARY DESTINATION ${PUNCHKIT_PYTHON_INSTALL_DIR}/punchkit)
install(FILES punchkit/__init__.py DESTINATION ${PUNCHKIT_PYTHON_INSTALL_DIR}/punchkit)

if(PUNCHKIT_BUILD_TESTS AND TARGET punchkit_cli)  # the tests compare against the program
  add_test(NAME PythonBindings
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(PythonBindings PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PUNCHKIT_CLI=$<TARGET_FILE:punchkit_cli>;PUNCHKIT_SOURCE_DIR=${CMAKE_SOURCE_DIR};MPLBACKEND=Agg")
endif()
