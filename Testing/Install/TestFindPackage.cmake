# Install.FindPackage: install the build tree into a fresh prefix, check the layout, build the
# consumer project (Testing/Install/consumer) with find_package(Developability) and nothing but
# CMAKE_PREFIX_PATH, and run it on a mesh with --check.
# Variables: BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR, PYTHON_DESTINATION and PYTHON_EXECUTABLE
# (empty: no Python package).
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "TestFindPackage.cmake: ${var} is not set")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${result}): ${command}")
  endif()
endfunction()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")

set(expected
  bin/developability
  include/developability/vtkDevelopabilityFlowFilter.h
  include/developability/vtkDevelopabilitySeamCutFilter.h
  include/developability/vtkDevelopabilityFlattenFilter.h
  include/developability/vtkDevelopabilitySubdivideFilter.h
  include/developability/vtkDevelopabilityArrayNames.h
  include/developability/DevelopabilityFiltersModule.h
  lib/cmake/Developability/DevelopabilityConfig.cmake
  lib/cmake/Developability/DevelopabilityConfigVersion.cmake
  lib/cmake/Developability/DevelopabilityFilters-targets.cmake
  lib/cmake/Developability/DevelopabilityCore-targets.cmake
  include/developability/Errors.h
  include/developability/energy/Energy.h
  include/developability/flow/DevelopabilityFlow.h
  include/developability/pattern/CuttingPattern.h
  lib/libDevelopabilityCore.a)
if(PYTHON_DESTINATION)
  list(APPEND expected "${PYTHON_DESTINATION}/developability/__init__.py")
endif()
foreach(file IN LISTS expected)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${prefix}/${file}")
  endif()
endforeach()
file(GLOB filter_library "${prefix}/lib/libDevelopabilityFilters*.so*")
if(NOT filter_library)
  message(FATAL_ERROR "not installed: ${prefix}/lib/libDevelopabilityFilters.so")
endif()
message(STATUS "installed layout complete under ${prefix}")

# The installed CLI runs from the prefix (RPATH $ORIGIN/../lib).
run("${prefix}/bin/developability" --help OUTPUT_QUIET)

# A consumer that knows only the prefix: no VTK_DIR, no environment.
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}/Testing/Install/consumer" -B "${WORK_DIR}/consumer"
  -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}"
  "-DDEVELOPABLE_PATTERN_SOURCE=${SOURCE_DIR}/Examples/DevelopablePattern.cxx")
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/consumer")
run("${WORK_DIR}/consumer/DevelopablePattern" "${SOURCE_DIR}/Data/bumpy_icosphere.obj"
  "${WORK_DIR}/layout.vtp" --check)
if(NOT EXISTS "${WORK_DIR}/layout.vtp")
  message(FATAL_ERROR "the consumer wrote no layout")
endif()
run("${WORK_DIR}/consumer/EvaluateSphere")
message(STATUS "find_package(Developability) consumers (Filters and Core) built and ran")

# The installed Python package imports from the prefix alone.
if(PYTHON_DESTINATION AND PYTHON_EXECUTABLE)
  run("${CMAKE_COMMAND}" -E env "PYTHONPATH=${prefix}/${PYTHON_DESTINATION}"
    "${PYTHON_EXECUTABLE}" -c
    "from developability import vtkDevelopabilityFlowFilter\nf = vtkDevelopabilityFlowFilter()\nassert f.GetMaximumIterations() == 200\nprint('installed package imports:', f.GetClassName())")
endif()
