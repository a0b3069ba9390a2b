# Benchmarks (Google Benchmark); tools/bench runs them and prints a table.
find_package(benchmark REQUIRED)
file(GLOB RSTATION_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(rstation_bench ${RSTATION_BENCH_SOURCES})
target_link_libraries(rstation_bench PRIVATE rstation_engine rstation_app rstation_render benchmark::benchmark_main)
target_compile_definitions(rstation_bench PRIVATE RSTATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
