# Developability Core: the whole engine, pure C++17 + Eigen (+ OpenMP). No VTK.
add_library(DevelopabilityCore STATIC
  src/Parameters.cpp
  src/flatten/BoundaryMode.cpp
  src/io/MeshFileCheck.cpp
  src/io/OutputFile.cpp
  src/mesh/HalfedgeMesh.cpp
  src/mesh/MeshGeometry.cpp
  src/mesh/PolygonTriangulation.cpp
  src/mesh/SurfaceDistance.cpp
  src/mesh/ProceduralMeshes.cpp
  src/mesh/TriangleMesh.cpp
  src/energy/CombinatorialEnergy.cpp
  src/energy/CovarianceEnergy.cpp
  src/energy/CovarianceMaxEnergy.cpp
  src/energy/Energy.cpp
  src/energy/EnergyAssembly.cpp
  src/energy/IntrinsicEnergy.cpp
  src/optim/GradientDescent.cpp
  src/optim/LBFGS.cpp
  src/optim/LineSearch.cpp
  src/optim/Optimizer.cpp
  src/flow/DevelopabilityFlow.cpp
  src/flow/FlowObjective.cpp
  src/flow/FlowState.cpp
  src/flow/Remeshing.cpp
  src/flow/Subdivision.cpp
  src/cut/CutGraph.cpp
  src/cut/CutMode.cpp
  src/cut/CutPieces.cpp
  src/cut/MeshCut.cpp
  src/cut/Punctures.cpp
  src/cut/SeamCurves.cpp
  src/cut/SeamCut.cpp
  src/cut/SeamPolylines.cpp
  src/cut/VertexAdjacency.cpp
  src/flatten/Bff.cpp
  src/flatten/CrackGluing.cpp
  src/flatten/CrackZipper.cpp
  src/flatten/Distortion.cpp
  src/flatten/DistortionSlits.cpp
  src/flatten/Flatten.cpp
  src/flatten/LayoutChecks.cpp
  src/flatten/OverlapSplitting.cpp
  src/flatten/Packing.cpp
  src/flatten/PieceMerging.cpp
  src/flatten/PieceReflattening.cpp
  src/flatten/Pieces.cpp
  src/flatten/TrialLayout.cpp
  src/pattern/BoundaryLoops.cpp
  src/pattern/CuttingPattern.cpp
  src/pattern/DxfWriter.cpp
  src/pattern/GlueTabs.cpp
  src/pattern/LabelPlacement.cpp
  src/pattern/PatternGeometry.cpp
  src/pattern/ScoreLines.cpp
  src/pattern/SeamLabels.cpp
  src/pattern/SeamRuns.cpp
  src/pattern/SvgWriter.cpp
  src/pattern/TriangleGrid.cpp
  src/rulings/Rulings.cpp)
add_library(Developability::Core ALIAS DevelopabilityCore)

target_include_directories(DevelopabilityCore
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
    "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(DevelopabilityCore PUBLIC Eigen3::Eigen)
# CHOLMOD (libsuitesparse-dev, installed by scripts/setup) for Flatten's factorizations; Eigen's
# SimplicialLDLT otherwise.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
  message(STATUS "Developability: Flatten uses CHOLMOD (${CHOLMOD_LIBRARY})")
  target_include_directories(DevelopabilityCore PRIVATE "${CHOLMOD_INCLUDE_DIR}")
  target_compile_definitions(DevelopabilityCore PRIVATE DEVELOPABILITY_HAS_CHOLMOD)
  target_link_libraries(DevelopabilityCore PRIVATE "${CHOLMOD_LIBRARY}")
else()
  message(STATUS "Developability: CHOLMOD not found, Flatten uses Eigen's SimplicialLDLT")
endif()
if(OpenMP_CXX_FOUND)
  target_link_libraries(DevelopabilityCore PUBLIC OpenMP::OpenMP_CXX)
endif()
target_compile_options(DevelopabilityCore PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
set_target_properties(DevelopabilityCore PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Installed and exported as Developability::Core (find_package(Developability)): the static library
# and its headers (include/developability/<section>/...). The filters link it privately.
set_target_properties(DevelopabilityCore PROPERTIES EXPORT_NAME Core)
install(TARGETS DevelopabilityCore EXPORT DevelopabilityCoreTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT development)
install(DIRECTORY include/developability DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
  COMPONENT development FILES_MATCHING PATTERN "*.h")
install(EXPORT DevelopabilityCoreTargets NAMESPACE Developability::
  FILE DevelopabilityCore-targets.cmake
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Developability" COMPONENT development)
