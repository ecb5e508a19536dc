paraview_add_plugin(Developability
  VERSION "${PROJECT_VERSION}"
  MODULES Developability::Filters
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML Developability.xml)
