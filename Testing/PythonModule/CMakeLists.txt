# Python.DevelopabilityPythonModule: the Python-wrapped filters (plain-VTK mode with
# DEVELOPABILITY_WRAP_PYTHON) imported by Debian's /usr/bin/python3, outside ParaView.
find_program(DEVELOPABILITY_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DEVELOPABILITY_SYSTEM_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(DEVELOPABILITY_SYSTEM_PYTHON "${Python3_EXECUTABLE}")
endif()
add_test(NAME Python.DevelopabilityPythonModule
  COMMAND "${DEVELOPABILITY_SYSTEM_PYTHON}"
    "${CMAKE_CURRENT_SOURCE_DIR}/TestDevelopabilityPythonModule.py")
set_tests_properties(Python.DevelopabilityPythonModule PROPERTIES TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${DEVELOPABILITY_PYTHON_MODULE_DESTINATION}")
