# The `developability` command-line program: a VTK application around the filters.
add_executable(developability developability.cxx CuttingPattern.cxx CuttingPattern.h)
target_link_libraries(developability PRIVATE
  Developability::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOLegacy)
target_compile_options(developability PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
vtk_module_autoinit(TARGETS developability
  MODULES VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOLegacy)
