# Google Benchmark target for the hot paths: run build/bench/vic_bench
# (configure with -DVIC_BUILD_BENCH=OFF to build without Google Benchmark).
add_executable(vic_bench
  dynamics_bench.cpp
  sim_bench.cpp
  verify_bench.cpp
  designer_bench.cpp
  exact_bench.cpp
)
# tests/random_schedule.h: the random schedules the tests use too.
target_include_directories(vic_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(vic_bench PRIVATE vic_core vic_sim vic_designer vic_io Ceres::ceres benchmark::benchmark benchmark::benchmark_main vic_warnings)
# The designer's benchmarks run the Jet simulations the designer runs: built
# with the designer's inlining budgets (top-level CMakeLists.txt), the
# others as the libraries they measure are.
set_source_files_properties(designer_bench.cpp PROPERTIES COMPILE_OPTIONS
  "$<TARGET_PROPERTY:vic_jet_inlining,INTERFACE_COMPILE_OPTIONS>")
