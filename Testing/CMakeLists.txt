find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(Core)
add_subdirectory(Filters)
add_subdirectory(CLI)
add_subdirectory(Python)
add_subdirectory(Benchmarks)
