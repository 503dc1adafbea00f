# overtop_bench: Google Benchmark figures for docs/performance.md (run by hand, not in CI).
find_package(benchmark REQUIRED)
file(GLOB OVERTOP_BENCH_SOURCES CONFIGURE_DEPENDS *.cpp)
if(OVERTOP_BENCH_SOURCES)
  add_executable(overtop_bench ${OVERTOP_BENCH_SOURCES})
  target_link_libraries(overtop_bench PRIVATE overtop_app benchmark::benchmark_main overtop_warnings)
  target_compile_definitions(overtop_bench PRIVATE OVERTOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
