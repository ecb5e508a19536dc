# Plain-VTK mode only (included from the top-level CMakeLists.txt after vtk_module_build):
# the Python wrapping of Developability::Filters and the CMake package config of the install
# tree (lib/cmake/Developability/DevelopabilityConfig.cmake → Developability::Filters and
# Developability::Core).

# ---------------------------------------------------------------------------
# Python: `from developability import vtkDevelopabilityFlowFilter` with PYTHONPATH set to
# ${CMAKE_BINARY_DIR}/${DEVELOPABILITY_PYTHON_MODULE_DESTINATION} (build tree) or to
# <prefix>/${DEVELOPABILITY_PYTHON_MODULE_DESTINATION} (install tree). Needs a VTK with Python
# wrapping (Debian's python3-vtk9, or ParaView's VTK, whose vtkmodules /usr/bin/python3 imports).
# ---------------------------------------------------------------------------
set(developability_python_possible OFF)
if(VTK_WRAP_PYTHON AND TARGET VTK::WrappingPythonCore AND TARGET VTK::WrapPython
    AND TARGET VTK::WrapHierarchy)
  set(developability_python_possible ON)
endif()
option(DEVELOPABILITY_WRAP_PYTHON
  "Wrap the filters for Python (plain-VTK mode; needs a Python-wrapped VTK)"
  ${developability_python_possible})
if(DEVELOPABILITY_WRAP_PYTHON AND NOT developability_python_possible)
  message(FATAL_ERROR
    "DEVELOPABILITY_WRAP_PYTHON: this VTK (${VTK_DIR}) has no Python wrapping tools "
    "(VTK_WRAP_PYTHON='${VTK_WRAP_PYTHON}'); install python3-vtk9 or turn the option off.")
endif()

# Where VTK's own Python modules go inside a prefix ("lib/python3/dist-packages" on Debian),
# so that an install into /usr lands where /usr/bin/python3 looks.
if(VTK_PYTHONPATH)
  set(developability_python_default "${VTK_PYTHONPATH}")
else()
  set(developability_python_default "${CMAKE_INSTALL_LIBDIR}/python3/site-packages")
endif()
set(DEVELOPABILITY_PYTHON_MODULE_DESTINATION "${developability_python_default}" CACHE STRING
  "Python package directory, relative to the build tree and to the install prefix")

if(DEVELOPABILITY_WRAP_PYTHON)
  vtk_module_wrap_python(
    MODULES ${developability_modules}
    TARGET Developability::PythonModules
    WRAPPED_MODULES developability_wrapped_modules
    PYTHON_PACKAGE developability
    MODULE_DESTINATION "${DEVELOPABILITY_PYTHON_MODULE_DESTINATION}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Developability"
    INSTALL_HEADERS OFF
    BUILD_STATIC OFF)
  # The package: re-export the classes of the wrapped module (developability.DevelopabilityFilters).
  set(developability_python_init
    "${CMAKE_BINARY_DIR}/${DEVELOPABILITY_PYTHON_MODULE_DESTINATION}/developability/__init__.py")
  file(WRITE "${developability_python_init}"
    "\"\"\"VTK filters of the Developability engine (Stein, Grinspun, Crane 2018).\"\"\"\n"
    "from .DevelopabilityFilters import *  # noqa: F401,F403\n")
  install(FILES "${developability_python_init}"
    DESTINATION "${DEVELOPABILITY_PYTHON_MODULE_DESTINATION}/developability"
    COMPONENT python)
  message(STATUS "Developability: Python wrapping on (package developability in "
    "${CMAKE_BINARY_DIR}/${DEVELOPABILITY_PYTHON_MODULE_DESTINATION})")
else()
  message(STATUS "Developability: Python wrapping off")
endif()

# ---------------------------------------------------------------------------
# CMake package config: find_package(Developability) finds VTK first, through the VTK_DIR used
# for this build as a hint (ParaView's VTK lives where find_package(VTK) does not look).
# ---------------------------------------------------------------------------
include(CMakePackageConfigHelpers)
set(DEVELOPABILITY_VTK_DIR "${VTK_DIR}")
set(DEVELOPABILITY_EXPORTED_VTK_COMPONENTS
  "CommonCore CommonDataModel CommonExecutionModel FiltersCore ParallelCore")
set(developability_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/Developability")
if(OpenMP_CXX_FOUND)
  set(DEVELOPABILITY_CORE_USES_OPENMP TRUE)
else()
  set(DEVELOPABILITY_CORE_USES_OPENMP FALSE)
endif()
configure_package_config_file(
  "${PROJECT_SOURCE_DIR}/cmake/DevelopabilityConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/cmake-install/DevelopabilityConfig.cmake"
  INSTALL_DESTINATION "${developability_cmake_dir}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/cmake-install/DevelopabilityConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/cmake-install/DevelopabilityConfig.cmake"
  "${CMAKE_BINARY_DIR}/cmake-install/DevelopabilityConfigVersion.cmake"
  DESTINATION "${developability_cmake_dir}"
  COMPONENT development)
