# pvpython tests: only where ParaView (and so pvpython) exists; elsewhere a test that reports the
# skip, so the summary says why.
if(DEVELOPABILITY_BUILD_PARAVIEW_PLUGIN)
  find_program(DEVELOPABILITY_PVPYTHON pvpython REQUIRED)
  set(plugin_dir
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/Developability")
  set(plugin_file "${plugin_dir}/Developability.so")
  add_test(NAME Python.DevelopabilityFlowPlugin
    COMMAND "${DEVELOPABILITY_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestDevelopabilityFlowPlugin.py"
      "${plugin_file}" "${PROJECT_SOURCE_DIR}/Plugin/Developability.xml"
      "${PROJECT_SOURCE_DIR}/../shared/data")
  set_tests_properties(Python.DevelopabilityFlowPlugin PROPERTIES TIMEOUT 300)

  # The properties panel: groups, documented defaults and ranges, advanced properties, XML
  # defaults and ranges against the C++ headers.
  add_test(NAME Python.DevelopabilityPluginXml
    COMMAND "${DEVELOPABILITY_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestDevelopabilityPluginXml.py"
      "${plugin_file}" "${PROJECT_SOURCE_DIR}/Plugin/Developability.xml")
  set_tests_properties(Python.DevelopabilityPluginXml PROPERTIES TIMEOUT 120)

  # The cutting-pattern writer through File -> Save Data (the writer factory and SaveData).
  add_test(NAME Python.DevelopabilityPatternWriter
    COMMAND "${DEVELOPABILITY_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestDevelopabilityPatternWriter.py" "${plugin_file}"
      "${PROJECT_SOURCE_DIR}/Data/bumpy_icosphere.obj" "${CMAKE_CURRENT_BINARY_DIR}/pattern-writer-test")
  set_tests_properties(Python.DevelopabilityPatternWriter PROPERTIES TIMEOUT 180)

  # Out-of-range and NaN property values set from pvpython are reported as warnings.
  add_test(NAME Python.DevelopabilityPropertyWarnings
    COMMAND "${DEVELOPABILITY_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestDevelopabilityPropertyWarnings.py" "${plugin_file}")
  set_tests_properties(Python.DevelopabilityPropertyWarnings PROPERTIES TIMEOUT 120)

  # Flow snapshots as time steps, served without running the flow again.
  add_test(NAME Python.DevelopabilityFlowSnapshots
    COMMAND "${DEVELOPABILITY_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestDevelopabilityFlowSnapshots.py" "${plugin_file}")
  set_tests_properties(Python.DevelopabilityFlowSnapshots PROPERTIES TIMEOUT 180)

  # ParaView's distributed engine: pvserver over 127.0.0.1 with one process and, where mpiexec
  # exists, with two MPI ranks; the chain must reproduce the builtin session's result.
  find_program(DEVELOPABILITY_PVSERVER pvserver REQUIRED)
  find_program(DEVELOPABILITY_MPIEXEC NAMES mpiexec mpirun)
  add_test(NAME Python.DevelopabilityServer
    COMMAND "${DEVELOPABILITY_PVPYTHON}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestDevelopabilityServer.py" "${plugin_file}"
      "${CMAKE_CURRENT_BINARY_DIR}/server-test" "${PROJECT_SOURCE_DIR}/Data/bumpy_icosphere.obj"
      "${DEVELOPABILITY_PVSERVER}" "${DEVELOPABILITY_MPIEXEC}")
  set_tests_properties(Python.DevelopabilityServer PROPERTIES TIMEOUT 400)

  # The ParaView GUI under Xvfb (paraview --dr --script=... --exit, fresh HOME, the plugin
  # auto-loaded from PV_PLUGIN_PATH). RunGuiTest.sh kills ParaView after 240 s.
  find_program(DEVELOPABILITY_PARAVIEW paraview)
  find_program(DEVELOPABILITY_XVFB_RUN xvfb-run)
  if(DEVELOPABILITY_PARAVIEW AND DEVELOPABILITY_XVFB_RUN)
    add_test(NAME GUI.DevelopabilityPlugin
      COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/RunGuiTest.sh" "${DEVELOPABILITY_PARAVIEW}"
        "${plugin_dir}" "${CMAKE_CURRENT_SOURCE_DIR}/TestDevelopabilityGUI.py"
        "${CMAKE_CURRENT_BINARY_DIR}/gui-test")
    set_tests_properties(GUI.DevelopabilityPlugin PROPERTIES TIMEOUT 300)
    # The plugin's GUI behaviours, with a driver that clicks and reads screenshots: abort
    # mid-flow, snapshots opening on the result, the layout in its own view, the seams' display.
    add_test(NAME GUI.DevelopabilityBehaviors
      COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/RunGuiSessionTest.sh" "${DEVELOPABILITY_PARAVIEW}"
        "${plugin_dir}" "${CMAKE_CURRENT_SOURCE_DIR}/TestDevelopabilityGUIBehaviors.py"
        "${CMAKE_CURRENT_BINARY_DIR}/gui-behaviors" "${PROJECT_SOURCE_DIR}")
    set_tests_properties(GUI.DevelopabilityBehaviors PROPERTIES TIMEOUT 600)
    # The limitation the README states: connected to a pvserver, the abort button stays
    # disabled and a click changes nothing.
    add_test(NAME GUI.DevelopabilityNoAbortOnServer
      COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/RunGuiSessionTest.sh" "${DEVELOPABILITY_PARAVIEW}"
        "${plugin_dir}" "${CMAKE_CURRENT_SOURCE_DIR}/TestDevelopabilityGUIServerAbort.py"
        "${CMAKE_CURRENT_BINARY_DIR}/gui-no-abort-on-server" "${PROJECT_SOURCE_DIR}" server)
    set_tests_properties(GUI.DevelopabilityNoAbortOnServer PROPERTIES TIMEOUT 600)
    # The demo's screenshot of the GUI (Examples/screenshot_gui.sh, needs xdotool and import).
    add_test(NAME GUI.MetricsScreenshot
      COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/TestMetricsScreenshot.sh" "${PROJECT_SOURCE_DIR}"
        "${plugin_dir}" "${CMAKE_CURRENT_BINARY_DIR}/metrics-screenshot")
    set_tests_properties(GUI.MetricsScreenshot PROPERTIES TIMEOUT 200)
  else()
    add_test(NAME GUI.SkippedWithoutParaViewGUI
      COMMAND sh -c "echo 'GUI test skipped: paraview or xvfb-run not found (packages paraview, xvfb).'; exit 77")
    set_tests_properties(GUI.SkippedWithoutParaViewGUI PROPERTIES SKIP_RETURN_CODE 77)
  endif()

  # The pvpython examples of Examples/, with small iteration counts; each asserts its results.
  set(examples_dir "${PROJECT_SOURCE_DIR}/Examples")
  add_test(NAME Examples.Pipeline
    COMMAND "${DEVELOPABILITY_PVPYTHON}" --force-offscreen-rendering "${examples_dir}/pipeline.py"
      "${PROJECT_SOURCE_DIR}/Data/bumpy_icosphere.obj" --plugin "${plugin_file}"
      --iterations 30 --levels 0 --output-dir "${CMAKE_CURRENT_BINARY_DIR}/examples-pipeline")
  add_test(NAME Examples.CompareEnergies
    COMMAND "${DEVELOPABILITY_PVPYTHON}" --force-offscreen-rendering
      "${examples_dir}/compare_energies.py" "${PROJECT_SOURCE_DIR}/Data/bumpy_icosphere.obj"
      --plugin "${plugin_file}" --iterations 20)
  add_test(NAME Examples.CustomSchedule
    COMMAND "${DEVELOPABILITY_PVPYTHON}" --force-offscreen-rendering
      "${examples_dir}/custom_schedule.py" "${PROJECT_SOURCE_DIR}/Data/bumpy_icosphere.obj"
      --plugin "${plugin_file}" --budgets 20,10,4)
  set_tests_properties(Examples.Pipeline Examples.CompareEnergies Examples.CustomSchedule
    PROPERTIES TIMEOUT 300)
else()
  add_test(NAME Python.SkippedWithoutParaView
    COMMAND sh -c "echo 'pvpython tests skipped: this build has no ParaView (plain VTK mode); they run in the ParaView environment (./scripts/test).'; exit 77")
  set_tests_properties(Python.SkippedWithoutParaView PROPERTIES SKIP_RETURN_CODE 77)
endif()
