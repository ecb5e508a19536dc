# The `developability` command-line program: a VTK application around the filters, one source file
# per command. The metrics are the Filters module's (vtkDevelopabilityDesignMetrics.h).
# Built as build/bin/developability (the top-level CMAKE_RUNTIME_OUTPUT_DIRECTORY).
add_executable(developability
  developability.cxx
  CommandLine.cxx
  CommandLine.h
  MeshFiles.cxx
  FlowCommand.cxx
  SubdivideCommand.cxx
  CutCommand.cxx
  FlattenCommand.cxx
  PipelineCommand.cxx
  MetricsCommand.cxx)
target_link_libraries(developability PRIVATE
  Developability::Filters Developability::Core
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore
  VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOLegacy)
target_compile_options(developability PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
vtk_module_autoinit(TARGETS developability
  MODULES VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOLegacy)
# Installed in bin/, finding the filter library in lib/ (plain VTK) or next to the plugin.
if(DEVELOPABILITY_BUILD_PARAVIEW_PLUGIN)
  set(developability_filters_rpath
    "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/Developability")
else()
  set(developability_filters_rpath "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
set_target_properties(developability PROPERTIES INSTALL_RPATH "${developability_filters_rpath}")
install(TARGETS developability RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)

