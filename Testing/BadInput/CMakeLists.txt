# The bad-input corpus (generated at test time by generate_bad_inputs.py, Python 3
# standard library only) through the CLI's flow, cut, flatten, subdivide and pipeline: no crash, no hang, refused
# inputs named, the scaled meshes give the unscaled result (README.md, "Bad input").
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME BadInput.CommandLine
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBadInput.py"
    $<TARGET_FILE:developability> "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/work")
set_tests_properties(BadInput.CommandLine PROPERTIES TIMEOUT 900)

# Mutations of PLY, STL, OBJ and VTP seeds read by the command line: exit 0 or 1, never a crash.
add_test(NAME BadInput.MutatedFiles
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/mutate_mesh_files.py"
    $<TARGET_FILE:developability> "${CMAKE_CURRENT_BINARY_DIR}/work-mutated" 100)
set_tests_properties(BadInput.MutatedFiles PROPERTIES TIMEOUT 600)

# The same corpus through each filter of the ParaView plugin, opened by ParaView's readers in
# pvpython (TestBadInputFilters.py, one pvpython process per case).
if(DEVELOPABILITY_BUILD_PARAVIEW_PLUGIN)
  find_program(DEVELOPABILITY_PVPYTHON pvpython REQUIRED)
  set(plugin_file "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/Developability/Developability.so")
  add_test(NAME BadInput.Filters
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBadInputFilters.py"
      "${DEVELOPABILITY_PVPYTHON}" "${plugin_file}" "${PROJECT_SOURCE_DIR}"
      "${CMAKE_CURRENT_BINARY_DIR}/work-filters")
  set_tests_properties(BadInput.Filters PROPERTIES TIMEOUT 900)
endif()
