# Core tests: GoogleTest + Eigen only (no VTK).
add_executable(DevelopabilityCoreTests
  TestCombinatorialEnergy.cpp
  TestCovarianceEnergy.cpp
  TestCovarianceMaxEnergy.cpp
  TestCuttingPattern.cpp
  TestDevelopabilityFlow.cpp
  TestEnergyAssembly.cpp
  TestEvaluateDevelopability.cpp
  TestFileIO.cpp
  TestFlatten.cpp
  TestHalfedgeMesh.cpp
  TestIntrinsicEnergy.cpp
  TestMeshGeometry.cpp
  TestOptimizer.cpp
  TestParameters.cpp
  TestPolygonTriangulation.cpp
  TestSurfaceDistance.cpp
  TestProceduralMeshes.cpp
  TestRegressions.cpp
  TestRemeshing.cpp
  TestRulings.cpp
  TestSeamCut.cpp
  TestSubdivision.cpp
  TestTriangleMesh.cpp)
target_link_libraries(DevelopabilityCoreTests PRIVATE Developability::Core GTest::gtest_main)
target_compile_definitions(DevelopabilityCoreTests PRIVATE
  DEVELOPABILITY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(DevelopabilityCoreTests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
gtest_discover_tests(DevelopabilityCoreTests TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)
