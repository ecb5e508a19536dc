# libFuzzer targets over the Core (DEVELOPABILITY_BUILD_FUZZING, clang; run by scripts/test --fuzz).
# Everything in the build is compiled with -fsanitize=fuzzer-no-link,address,undefined (top-level
# CMakeLists.txt); the fuzz targets link libFuzzer's driver.
add_executable(developability-fuzz-mesh FuzzMesh.cpp FuzzMeshEncoding.h)
target_link_libraries(developability-fuzz-mesh PRIVATE Developability::Core)
target_compile_options(developability-fuzz-mesh PRIVATE -Wall -Wextra)
target_link_options(developability-fuzz-mesh PRIVATE -fsanitize=fuzzer)

# The checks of mesh files before VTK's readers (PLY, STL, OBJ bytes); writes its own seeds.
add_executable(developability-fuzz-mesh-file FuzzMeshFile.cpp)
target_link_libraries(developability-fuzz-mesh-file PRIVATE Developability::Core)
target_compile_options(developability-fuzz-mesh-file PRIVATE -Wall -Wextra)
target_link_options(developability-fuzz-mesh-file PRIVATE -fsanitize=fuzzer)

# The seed corpus, written at run time (no binary files in the repository).
add_executable(developability-fuzz-seeds WriteFuzzSeeds.cpp FuzzMeshEncoding.h)
target_link_libraries(developability-fuzz-seeds PRIVATE Developability::Core)
target_compile_options(developability-fuzz-seeds PRIVATE -Wall -Wextra)
