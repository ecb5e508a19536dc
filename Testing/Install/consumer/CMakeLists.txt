# A separate VTK application built against an installed Developability tree: what a user does.
#   cmake -S Testing/Install/consumer -B B -DCMAKE_PREFIX_PATH=<prefix> \
#     -DDEVELOPABLE_PATTERN_SOURCE=<repo>/Examples/DevelopablePattern.cxx
# VTK is found by DevelopabilityConfig.cmake (the VTK_DIR of the Developability build as a hint).
cmake_minimum_required(VERSION 3.16)
project(DevelopabilityConsumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(DEVELOPABLE_PATTERN_SOURCE "${CMAKE_CURRENT_LIST_DIR}/../../../Examples/DevelopablePattern.cxx"
  CACHE FILEPATH "The example program to build")

find_package(Developability REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel
  IOGeometry IOPLY IOXML IOLegacy)

add_executable(DevelopablePattern "${DEVELOPABLE_PATTERN_SOURCE}")
target_link_libraries(DevelopablePattern PRIVATE Developability::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOLegacy)
vtk_module_autoinit(TARGETS DevelopablePattern
  MODULES VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOLegacy)

# The engine alone: Developability::Core brings Eigen (and OpenMP), no VTK.
add_executable(EvaluateSphere "${CMAKE_CURRENT_LIST_DIR}/EvaluateSphere.cpp")
target_link_libraries(EvaluateSphere PRIVATE Developability::Core)
