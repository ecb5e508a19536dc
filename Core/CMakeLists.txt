# Developability Core: the whole engine, pure C++17 + Eigen (+ OpenMP). No VTK.
add_library(DevelopabilityCore STATIC
  src/CombinatorialEnergy.cpp
  src/CovarianceEnergy.cpp
  src/CovarianceMaxEnergy.cpp
  src/DevelopabilityFlow.cpp
  src/EnergyAssembly.cpp
  src/Flatten.cpp
  src/Energy.cpp
  src/HalfedgeMesh.cpp
  src/IntrinsicEnergy.cpp
  src/MeshCut.cpp
  src/MeshGeometry.cpp
  src/Optimizer.cpp
  src/ProceduralMeshes.cpp
  src/Remeshing.cpp
  src/SeamCut.cpp
  src/Subdivision.cpp
  src/TriangleMesh.cpp)
add_library(Developability::Core ALIAS DevelopabilityCore)

target_include_directories(DevelopabilityCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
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
