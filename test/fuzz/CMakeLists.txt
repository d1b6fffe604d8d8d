# libFuzzer targets (clang only; configure with -DTEBVS_FUZZ=ON, see test/fuzz/run.sh). The
# library is built with -fsanitize=fuzzer-no-link,address,undefined, the targets with
# -fsanitize=fuzzer.
function(tebvs_add_fuzzer name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE tebvs)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

tebvs_add_fuzzer(fuzz_problem_json fuzz_problem_json.cc)
tebvs_add_fuzzer(fuzz_ros_map fuzz_ros_map.cc)
tebvs_add_fuzzer(fuzz_sweep_grid fuzz_sweep_grid.cc)
target_link_libraries(fuzz_sweep_grid PRIVATE tebvs_cli)
tebvs_add_fuzzer(fuzz_scenario_json fuzz_scenario_json.cc)
tebvs_add_fuzzer(fuzz_pgm fuzz_pgm.cc)
tebvs_add_fuzzer(fuzz_sweep_rows fuzz_sweep_rows.cc)
target_link_libraries(fuzz_sweep_rows PRIVATE tebvs_cli)
tebvs_add_fuzzer(fuzz_ros_params fuzz_ros_params.cc)
