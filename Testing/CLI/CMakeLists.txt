add_test(NAME CLI.CommandLine
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestCommandLine.sh" $<TARGET_FILE:developability>
    "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/work")
set_tests_properties(CLI.CommandLine PROPERTIES TIMEOUT 300)
add_test(NAME CLI.MetricsPipeline
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestMetricsPipeline.sh" $<TARGET_FILE:developability>
    "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/work-metrics")
set_tests_properties(CLI.MetricsPipeline PROPERTIES TIMEOUT 300)
add_test(NAME CLI.Determinism
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestDeterminism.sh" $<TARGET_FILE:developability>
    "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/work-determinism")
set_tests_properties(CLI.Determinism PROPERTIES TIMEOUT 300)
add_test(NAME CLI.ReferenceOutputs
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestReferenceOutputs.sh" $<TARGET_FILE:developability>
    "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/../shared/data"
    "${CMAKE_CURRENT_BINARY_DIR}/work-reference"
    "${CMAKE_CURRENT_SOURCE_DIR}/ReferenceOutputs-vtk${VTK_MAJOR_VERSION}.${VTK_MINOR_VERSION}.sha256")
set_tests_properties(CLI.ReferenceOutputs PROPERTIES TIMEOUT 600)
add_test(NAME CLI.DevelopableInputs
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestDevelopableInputs.sh" $<TARGET_FILE:developability>
    "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/work-developable")
set_tests_properties(CLI.DevelopableInputs PROPERTIES TIMEOUT 300)
add_test(NAME CLI.FileSafety
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestFileSafety.sh" $<TARGET_FILE:developability>
    "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/work-files")
set_tests_properties(CLI.FileSafety PROPERTIES TIMEOUT 300)
