# The `developability` command-line program: a VTK application around the filters. The metrics of
# SPEC §6 (DesignMetrics) use the Core directly for the angle defects and Σλ.
add_executable(developability developability.cxx CuttingPattern.cxx CuttingPattern.h
  DesignMetrics.cxx DesignMetrics.h)
target_link_libraries(developability PRIVATE
  Developability::Filters Developability::Core
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore
  VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOLegacy)
target_compile_options(developability PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
vtk_module_autoinit(TARGETS developability
  MODULES VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOLegacy)
