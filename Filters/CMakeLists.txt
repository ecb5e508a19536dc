# One VTK module, no ParaView calls: it builds against ParaView's VTK 9.2 and Debian's VTK 9.1.
set(classes
  vtkDevelopabilityAlgorithm
  vtkDevelopabilityFlattenFilter
  vtkDevelopabilityFlowFilter
  vtkDevelopabilityMetricsFilter
  vtkDevelopabilityPatternWriter
  vtkDevelopabilityRulingsFilter
  vtkDevelopabilitySeamCutFilter
  vtkDevelopabilitySubdivideFilter)

vtk_module_add_module(Developability::Filters
  CLASSES ${classes}
  NOWRAP_HEADERS vtkDevelopabilityArrayNames.h vtkDevelopabilityDesignMetrics.h
  PRIVATE_HEADERS vtkDevelopabilityAlgorithmInternals.h vtkDevelopabilityDistributedInput.h
    vtkDevelopabilityMeshConversion.h
  SOURCES vtkDevelopabilityDesignMetrics.cxx vtkDevelopabilityDistributedInput.cxx
    vtkDevelopabilityMeshConversion.cxx)
vtk_module_link(Developability::Filters PRIVATE Developability::Core)
vtk_module_compile_options(Developability::Filters PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
