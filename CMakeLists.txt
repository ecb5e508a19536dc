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
option(DEVELOPABILITY_CORE_ONLY
  "Build only the VTK-free Core and its GoogleTest tests: no VTK, no filters, plugin or CLI" OFF)
option(DEVELOPABILITY_SANITIZE
  "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer (Core-only builds)" OFF)
option(DEVELOPABILITY_BUILD_FUZZING
  "Build the libFuzzer targets of Testing/Fuzz (Core-only builds, clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Fixed build-tree layout (build/bin, build/lib: docs/build.md), independent of any install prefix.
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
# Sanitizers and fuzzing: only the VTK-free Core is instrumented (VTK, Qt and OpenMPI are not
# built with sanitizers, so they stay out of these builds).
# ---------------------------------------------------------------------------
if((DEVELOPABILITY_SANITIZE OR DEVELOPABILITY_BUILD_FUZZING) AND NOT DEVELOPABILITY_CORE_ONLY)
  message(FATAL_ERROR
    "DEVELOPABILITY_SANITIZE and DEVELOPABILITY_BUILD_FUZZING need DEVELOPABILITY_CORE_ONLY=ON")
endif()
if(DEVELOPABILITY_BUILD_FUZZING)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR
      "DEVELOPABILITY_BUILD_FUZZING needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation everywhere; the fuzz targets link libFuzzer's main themselves.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(DEVELOPABILITY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------------------
# Core: pure C++17 + Eigen (+ OpenMP), no VTK.
# ---------------------------------------------------------------------------
add_subdirectory(Core)

if(DEVELOPABILITY_CORE_ONLY)
  if(DEVELOPABILITY_BUILD_TESTING)
    find_package(GTest REQUIRED)
    include(GoogleTest)
    add_subdirectory(Testing/Core)
  endif()
  if(DEVELOPABILITY_BUILD_FUZZING)
    add_subdirectory(Testing/Fuzz)
  endif()
  return()
endif()

# ---------------------------------------------------------------------------
# Filters (one VTK module) and, in the ParaView mode, the plugin.
# ---------------------------------------------------------------------------
set(DEVELOPABILITY_VTK_COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersGeneral
  IOGeometry IOPLY IOXML IOLegacy FiltersSources ParallelCore)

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
  # WrappingPythonCore + Python: optional, for the wrapping (cmake/DevelopabilityPackage.cmake).
  # The wrapping must compile against Debian's Python (VTK's), not a pyenv python3 first on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python of the VTK wrapping")
  endif()
  find_package(VTK REQUIRED COMPONENTS ${DEVELOPABILITY_VTK_COMPONENTS}
    OPTIONAL_COMPONENTS WrappingPythonCore Python)
  vtk_module_scan(
    MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
    REQUEST_MODULES Developability::Filters
    PROVIDES_MODULES developability_modules
    ENABLE_TESTS OFF)
  # Installs the library, the headers (include/developability) and the exported targets
  # (lib/cmake/Developability) for find_package(Developability).
  vtk_module_build(
    MODULES ${developability_modules}
    INSTALL_HEADERS ON
    HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/developability"
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Developability"
    INSTALL_EXPORT DevelopabilityTargets
    TARGET_NAMESPACE Developability
    PACKAGE DevelopabilityFilters)
  include(cmake/DevelopabilityPackage.cmake)
endif()

# ---------------------------------------------------------------------------
# Command-line program, examples and tests
# ---------------------------------------------------------------------------
add_subdirectory(Apps/developability)
add_subdirectory(Examples)
add_subdirectory(Data)
if(DEVELOPABILITY_BUILD_TESTING)
  add_subdirectory(Testing)
endif()
