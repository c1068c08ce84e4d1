# Benchmarks (BIIMAPS_BUILD_BENCHMARKS=ON); scripts/bench.sh runs them.
find_package(benchmark REQUIRED)
add_executable(pipeline_bench pipeline_bench.cc)
target_link_libraries(pipeline_bench PRIVATE biimaps_render biimaps_lint biimaps_schema
                      biimaps_compiler benchmark::benchmark)
