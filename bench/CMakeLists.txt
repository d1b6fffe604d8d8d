# Google Benchmark programs; bench/compare.py runs them and prints the comparison table.
find_package(benchmark REQUIRED)
add_executable(teb_bench teb_bench.cc)
target_compile_options(teb_bench PRIVATE ${TEBVS_WARNINGS})
target_include_directories(teb_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(teb_bench PRIVATE tebvs benchmark::benchmark nlohmann_json::nlohmann_json)
target_compile_definitions(teb_bench PRIVATE
  TEBVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TEBVS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

add_executable(collision_bench collision_bench.cc)
target_compile_options(collision_bench PRIVATE ${TEBVS_WARNINGS})
target_include_directories(collision_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(collision_bench PRIVATE tebvs benchmark::benchmark nlohmann_json::nlohmann_json)
target_compile_definitions(collision_bench PRIVATE
  TEBVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TEBVS_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
