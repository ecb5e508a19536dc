# The bad-input corpus of issue 9 (generated at test time by generate_bad_inputs.py, Python 3
# standard library only) through the CLI's flow, cut and flatten: no crash, no hang, refused
# inputs named, the scaled meshes give the unscaled result (README.md, "Bad input").
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME BadInput.CommandLine
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBadInput.py"
    $<TARGET_FILE:developability> "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/work")
set_tests_properties(BadInput.CommandLine PROPERTIES TIMEOUT 900)
