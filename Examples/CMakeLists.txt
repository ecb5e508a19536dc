# The `developability` command-line program: a VTK application around the filters. The metrics of
# SPEC §6 (DesignMetrics) use the Core directly for the angle defects and Σλ.
add_executable(developability developability.cxx
  DesignMetrics.cxx DesignMetrics.h)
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

# DevelopablePattern: the small VTK example program (reader → Flow → Seam Cut → Flatten → writer),
# built here and, by Install.FindPackage, against the installed tree (Testing/Install/consumer).
add_executable(DevelopablePattern DevelopablePattern.cxx)
target_link_libraries(DevelopablePattern PRIVATE Developability::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOLegacy)
target_compile_options(DevelopablePattern PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
vtk_module_autoinit(TARGETS DevelopablePattern
  MODULES VTK::IOGeometry VTK::IOPLY VTK::IOXML VTK::IOLegacy)
if(DEVELOPABILITY_BUILD_TESTING)
  add_test(NAME Examples.DevelopablePattern
    COMMAND DevelopablePattern "${PROJECT_SOURCE_DIR}/Data/bumpy_icosphere.obj"
      "${CMAKE_CURRENT_BINARY_DIR}/DevelopablePattern-layout.vtp" --check)
  set_tests_properties(Examples.DevelopablePattern PROPERTIES TIMEOUT 300)
endif()
