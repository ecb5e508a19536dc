# Install.FindPackage (plain-VTK mode): install into a temporary prefix and build the example
# against it with find_package(Developability).
if(DEVELOPABILITY_WRAP_PYTHON)
  set(python_destination "${DEVELOPABILITY_PYTHON_MODULE_DESTINATION}")
  set(python_executable "${Python3_EXECUTABLE}")
else()
  set(python_destination "")
  set(python_executable "")
endif()
add_test(NAME Install.FindPackage
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work" "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DPYTHON_DESTINATION=${python_destination}" "-DPYTHON_EXECUTABLE=${python_executable}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/TestFindPackage.cmake")
set_tests_properties(Install.FindPackage PROPERTIES TIMEOUT 600 RUN_SERIAL ON)
