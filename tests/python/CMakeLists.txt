# The Python module's tests (pytest, Debian's python3-pytest for the interpreter the module is built for):
# the module from the build tree (PYTHONPATH), the easel executable beside it for the comparisons.
add_test(NAME python_module
         COMMAND ${EASEL_PYTHON_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR} -q -p no:cacheprovider)
set_tests_properties(python_module PROPERTIES
  LABELS python TIMEOUT 900
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/app/python;EASEL_EXECUTABLE=$<TARGET_FILE:easel>;PYTHONDONTWRITEBYTECODE=1")
