# Google Benchmark programs; bench/compare.py runs them and prints the comparison table.
find_package(benchmark REQUIRED)

# tebvs_add_bench(NAME SOURCE): one benchmark program linked against the library.
function(tebvs_add_bench name source)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE ${TEBVS_WARNINGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE tebvs benchmark::benchmark nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE
    TEBVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TEBVS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endfunction()

tebvs_add_bench(teb_bench teb_bench.cc)
tebvs_add_bench(collision_bench collision_bench.cc)
# The 10^4-cycle closed-loop run (memory and planning time over time): docs/benchmarks.md.
tebvs_add_bench(long_run long_run.cc)
# The banded Cholesky against its alternatives; LAPACK's dpbtrf/dpbtrs only
# when CMake finds a LAPACK (a measuring instrument: the library does not use it).
tebvs_add_bench(banded_bench banded_bench.cc)
find_package(LAPACK QUIET)
if(LAPACK_FOUND)
  target_compile_definitions(banded_bench PRIVATE TEBVS_BENCH_LAPACK)
  target_link_libraries(banded_bench PRIVATE ${LAPACK_LIBRARIES})
endif()
# Per-call statistics of one planner planning a problem K times (cold, then warm).
tebvs_add_bench(plan_calls plan_calls.cc)
