# The plugin: the filters' server-manager XML and, when ParaView has its Qt GUI, an auto-start
# component for the GUI (pqDevelopabilityBehaviors.h: abort, snapshots opening on the result,
# the layout in its own view, the seams' display). pvpython and pvserver load the same plugin
# and never start the GUI component.
set(ui_interfaces)
set(ui_sources)
if(PARAVIEW_USE_QT)
  find_package(Qt5 REQUIRED COMPONENTS Core Widgets)
  set(CMAKE_AUTOMOC ON)
  paraview_plugin_add_auto_start(
    CLASS_NAME pqDevelopabilityBehaviors
    INTERFACES autostart_interfaces
    SOURCES autostart_sources)
  list(APPEND ui_interfaces ${autostart_interfaces})
  list(APPEND ui_sources ${autostart_sources} pqDevelopabilityBehaviors.cxx
    pqDevelopabilityBehaviors.h)
endif()

paraview_add_plugin(Developability
  VERSION "${PROJECT_VERSION}"
  UI_INTERFACES ${ui_interfaces}
  SOURCES ${ui_sources}
  MODULES Developability::Filters
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML Developability.xml)

if(PARAVIEW_USE_QT)
  target_link_libraries(Developability PRIVATE ParaView::pqApplicationComponents
    ParaView::pqComponents ParaView::pqCore ParaView::pqWidgets ParaView::RemotingViews
    ParaView::RemotingServerManager ParaView::RemotingAnimation Qt5::Core Qt5::Widgets)
endif()
