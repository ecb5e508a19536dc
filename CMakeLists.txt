cmake_minimum_required(VERSION 3.16)
project(Developability VERSION 0.1.0 LANGUAGES C CXX)

# ---------------------------------------------------------------------------
# Options
# ---------------------------------------------------------------------------
option(DEVELOPABILITY_BUILD_PARAVIEW_PLUGIN
  "Build against ParaView: the plugin, the VTK module, the CLI and all tests. OFF = plain VTK."
  ON)
option(DEVELOPABILITY_BUILD_TESTING "Build the GoogleTest and pvpython tests" ON)
option(DEVELOPABILITY_USE_OPENMP "Parallelize the Core with OpenMP" ON)
option(BUILD_SHARED_LIBS "Build the VTK module and the plugin as shared libraries" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Fixed build-tree layout (SPEC §2), independent of any install prefix.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(DEVELOPABILITY_USE_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
endif()

if(DEVELOPABILITY_BUILD_TESTING)
  enable_testing()
endif()

# ---------------------------------------------------------------------------
# Core: pure C++17 + Eigen (+ OpenMP), no VTK.
# ---------------------------------------------------------------------------
add_subdirectory(Core)

# ---------------------------------------------------------------------------
# Filters (one VTK module) and, in the ParaView mode, the plugin.
# ---------------------------------------------------------------------------
set(DEVELOPABILITY_VTK_COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersGeneral
  IOGeometry IOPLY IOXML IOLegacy FiltersSources)

if(DEVELOPABILITY_BUILD_PARAVIEW_PLUGIN)
  find_package(ParaView REQUIRED)
  if(NOT PARAVIEW_USE_QT)
    message(STATUS "ParaView was built without Qt: the plugin is still built for pvpython.")
  endif()
  # ParaView's VTK provides the components the CLI and tests need.
  find_package(VTK REQUIRED COMPONENTS ${DEVELOPABILITY_VTK_COMPONENTS})
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS developability_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    PLUGINS ${developability_plugins})
else()
  find_package(VTK REQUIRED COMPONENTS ${DEVELOPABILITY_VTK_COMPONENTS})
  vtk_module_scan(
    MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
    REQUEST_MODULES Developability::Filters
    PROVIDES_MODULES developability_modules
    ENABLE_TESTS OFF)
  vtk_module_build(
    MODULES ${developability_modules}
    INSTALL_HEADERS OFF
    PACKAGE DevelopabilityFilters)
endif()

# ---------------------------------------------------------------------------
# Command-line program and tests
# ---------------------------------------------------------------------------
add_subdirectory(Examples)
add_subdirectory(Data)
if(DEVELOPABILITY_BUILD_TESTING)
  add_subdirectory(Testing)
endif()
