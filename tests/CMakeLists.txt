include(GoogleTest)

# One executable per module test file: vic_add_test(name lib...) builds
# name.cpp and registers its tests with ctest.
function(vic_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main vic_warnings)
  target_compile_definitions(${name} PRIVATE VIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             VIC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# src/ (library)
# sim/
# designer/
# io/ and the command line
