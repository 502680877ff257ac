# Benchmarks: built by default, never run by CI. Each prints its figures; ratios are measured side by side.
add_executable(bench-pipeline BenchPipeline.cpp)
target_link_libraries(bench-pipeline PRIVATE ghost_gpu ghost_warnings)
