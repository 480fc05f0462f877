# Google Benchmark target for the hot paths: run build/vic_bench.
add_executable(vic_bench
)
target_link_libraries(vic_bench PRIVATE vic_core benchmark::benchmark benchmark::benchmark_main vic_warnings)
