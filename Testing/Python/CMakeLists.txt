# pvpython tests: only where ParaView (and so pvpython) exists; elsewhere a test that reports the
# skip, so the summary says why.
if(DEVELOPABILITY_BUILD_PARAVIEW_PLUGIN)
  find_program(DEVELOPABILITY_PVPYTHON pvpython REQUIRED)
  set(plugin_file
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/Developability/Developability.so")
  add_test(NAME Python.DevelopabilityFlowPlugin
    COMMAND "${DEVELOPABILITY_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestDevelopabilityFlowPlugin.py"
      "${plugin_file}" "${PROJECT_SOURCE_DIR}/Plugin/Developability.xml"
      "${PROJECT_SOURCE_DIR}/../shared/data")
  set_tests_properties(Python.DevelopabilityFlowPlugin PROPERTIES TIMEOUT 300)
else()
  add_test(NAME Python.SkippedWithoutParaView
    COMMAND sh -c "echo 'pvpython tests skipped: this build has no ParaView (plain VTK mode); they run in the ParaView environment (./scripts/test).'; exit 77")
  set_tests_properties(Python.SkippedWithoutParaView PROPERTIES SKIP_RETURN_CODE 77)
endif()
