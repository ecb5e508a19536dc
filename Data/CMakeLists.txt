# The generator of the procedural meshes in Data/ (Core only), and a test that the committed files
# are exactly what it writes.
add_executable(developability-generate-data GenerateDataMeshes.cpp)
target_link_libraries(developability-generate-data PRIVATE Developability::Core)

if(DEVELOPABILITY_BUILD_TESTING)
  set(data_meshes icosphere bumpy_icosphere open_cylinder open_cone noisy_developable_sheet torus cube)
  set(generated_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
  set(compare_commands "")
  foreach(mesh IN LISTS data_meshes)
    string(APPEND compare_commands
      " && ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_SOURCE_DIR}/${mesh}.obj ${generated_dir}/${mesh}.obj")
  endforeach()
  add_test(NAME Data.GeneratedMeshesAreUpToDate
    COMMAND sh -c "mkdir -p ${generated_dir} && $<TARGET_FILE:developability-generate-data> ${generated_dir}${compare_commands}")
endif()
