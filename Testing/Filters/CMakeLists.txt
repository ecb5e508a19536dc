# Filter tests: GoogleTest + VTK (the unit-test pattern of VTK's own filters).
add_executable(DevelopabilityFilterTests
  TestDevelopabilityAlgorithm.cxx
  TestDevelopabilityFlattenFilter.cxx
  TestDevelopabilityFlowFilter.cxx
  TestDevelopabilityMetricsFilter.cxx
  TestDevelopabilityPatternWriter.cxx
  TestDevelopabilityRulingsFilter.cxx
  TestDevelopabilitySeamCutFilter.cxx
  TestDevelopabilitySubdivideFilter.cxx
  TestMeshConversion.cxx)
target_link_libraries(DevelopabilityFilterTests PRIVATE
  Developability::Filters Developability::Core GTest::gtest_main
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore VTK::FiltersSources
  VTK::IOCore VTK::IOGeometry)
target_compile_options(DevelopabilityFilterTests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
gtest_discover_tests(DevelopabilityFilterTests TEST_PREFIX "Filters." DISCOVERY_TIMEOUT 60)
target_compile_definitions(DevelopabilityFilterTests PRIVATE
  DEVELOPABILITY_PLUGIN_XML="${PROJECT_SOURCE_DIR}/Plugin/Developability.xml"
  DEVELOPABILITY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One source for every parameter: the Core's table against the filters, the plugin XML and the CLI.
add_executable(DevelopabilityParameterSourcesTests TestParameterSources.cxx)
target_link_libraries(DevelopabilityParameterSourcesTests PRIVATE
  Developability::Filters Developability::Core GTest::gtest_main
  VTK::CommonCore VTK::CommonExecutionModel VTK::IOXMLParser)
target_compile_options(DevelopabilityParameterSourcesTests PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
target_compile_definitions(DevelopabilityParameterSourcesTests PRIVATE
  DEVELOPABILITY_PLUGIN_XML="${PROJECT_SOURCE_DIR}/Plugin/Developability.xml"
  DEVELOPABILITY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DEVELOPABILITY_CLI="$<TARGET_FILE:developability>")
add_dependencies(DevelopabilityParameterSourcesTests developability)
gtest_discover_tests(DevelopabilityParameterSourcesTests TEST_PREFIX "Filters." DISCOVERY_TIMEOUT 60)
