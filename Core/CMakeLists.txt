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
if(OpenMP_CXX_FOUND)
  target_link_libraries(DevelopabilityCore PUBLIC OpenMP::OpenMP_CXX)
endif()
target_compile_options(DevelopabilityCore PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
set_target_properties(DevelopabilityCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
