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
