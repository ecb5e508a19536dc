# Filter tests: GoogleTest + VTK (the unit-test pattern of VTK's own filters).
add_executable(DevelopabilityFilterTests
  TestDevelopabilityFlattenFilter.cxx
  TestDevelopabilityFlowFilter.cxx
  TestDevelopabilitySeamCutFilter.cxx
  TestDevelopabilitySubdivideFilter.cxx)
target_link_libraries(DevelopabilityFilterTests PRIVATE
  Developability::Filters GTest::gtest_main
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore VTK::FiltersSources)
target_compile_options(DevelopabilityFilterTests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
gtest_discover_tests(DevelopabilityFilterTests TEST_PREFIX "Filters." DISCOVERY_TIMEOUT 60)
target_compile_definitions(DevelopabilityFilterTests PRIVATE
  DEVELOPABILITY_PLUGIN_XML="${PROJECT_SOURCE_DIR}/Plugin/Developability.xml")
