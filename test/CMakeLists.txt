# Test suites, one executable per layer; gtest_discover_tests makes each TEST a ctest test.
find_package(GTest REQUIRED)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
include(GoogleTest)

set(TEBVS_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "The project's shared/ folder (reference problems, datasets)")

# tebvs_add_test(NAME SOURCES...): one test executable linked against the library.
function(tebvs_add_test name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${TEBVS_WARNINGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE tebvs Ceres::ceres Eigen3::Eigen GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    TEBVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TEBVS_SHARED_DIR="${TEBVS_SHARED_DIR}"
    TEBVS_BINARY="$<TARGET_FILE:tebvs_app>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB CORE_TESTS CONFIGURE_DEPENDS core/*_test.cc)
file(GLOB COSTS_TESTS CONFIGURE_DEPENDS costs/*_test.cc)
file(GLOB COLLISION_TESTS CONFIGURE_DEPENDS collision/*_test.cc)
file(GLOB TEB_TESTS CONFIGURE_DEPENDS teb/*_test.cc)
file(GLOB ADMM_TESTS CONFIGURE_DEPENDS admm/*_test.cc)
file(GLOB APPS_TESTS CONFIGURE_DEPENDS apps/*_test.cc)
file(GLOB SIM_TESTS CONFIGURE_DEPENDS sim/*_test.cc)
file(GLOB HOMOTOPY_TESTS CONFIGURE_DEPENDS homotopy/*_test.cc)
tebvs_add_test(core_tests ${CORE_TESTS})
tebvs_add_test(costs_tests ${COSTS_TESTS})
tebvs_add_test(collision_tests ${COLLISION_TESTS})
target_link_libraries(collision_tests PRIVATE fcl)
tebvs_add_test(teb_tests ${TEB_TESTS})
tebvs_add_test(admm_tests ${ADMM_TESTS})
tebvs_add_test(homotopy_tests ${HOMOTOPY_TESTS})
tebvs_add_test(sim_tests ${SIM_TESTS})
target_link_libraries(sim_tests PRIVATE nlohmann_json::nlohmann_json)
tebvs_add_test(apps_tests ${APPS_TESTS})
target_link_libraries(apps_tests PRIVATE tebvs_cli)
add_dependencies(apps_tests tebvs_app)

# docs/sweeps.md's GNU parallel recipe, when Debian's `parallel` is installed (scripts/deps.sh
# installs it).
find_program(TEBVS_GNU_PARALLEL parallel)
if(TEBVS_GNU_PARALLEL)
  add_test(NAME sweep_gnu_parallel_recipe
    COMMAND bash ${PROJECT_SOURCE_DIR}/test/apps/parallel_recipe.sh $<TARGET_FILE:tebvs_app>
            ${PROJECT_BINARY_DIR}/parallel_recipe)
endif()

# docs/sweeps.md's Slurm recipe on a real one-node cluster (munged, slurmctld, slurmd on this
# host, Debian's slurm-wlm and munge; .ci/run installs them): skipped, with a message, where they
# are missing. Not in a sanitizer build: it tests the recipe, not memory, and CI time counts.
if(NOT TEBVS_SANITIZE)
  add_test(NAME sweep_slurm_recipe
    COMMAND bash ${PROJECT_SOURCE_DIR}/test/apps/slurm_recipe.sh $<TARGET_FILE:tebvs_app>)
  set_tests_properties(sweep_slurm_recipe PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400)
endif()

# The installed package: install to a prefix, build examples/consumer against it, run it.
# Not in a sanitizer build: the consumer is built without the sanitizer, and an
# uninstrumented program cannot load the instrumented libtebvs.so (the runtime must come first).
if(NOT TEBVS_SANITIZE)
add_test(NAME consumer_install
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer_test
    -P ${PROJECT_SOURCE_DIR}/test/consumer_install.cmake)
endif()

# The package (test/package/): libtebvs.so exports namespace tebvs only; the installed
# program runs with no environment set; test/consumer builds against the installed
# package with its own core/options.h and nlohmann_json and runs (in a sanitizer build with
# the same sanitizer, so that it can load the instrumented library). The tests that install
# share the build tree's install_manifest.txt: one at a time.
add_test(NAME exported_symbols
  COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:tebvs>
          -P ${PROJECT_SOURCE_DIR}/test/package/check_exports.cmake)
add_test(NAME installed_program
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${PROJECT_SOURCE_DIR}/test/package/installed_program.cmake)
set(_consumer_flags "")
if(TEBVS_SANITIZE)
  set(_consumer_flags "-DCXX_FLAGS=-fsanitize=${TEBVS_SANITIZE} -fno-sanitize-recover=all")
endif()
add_test(NAME package_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          ${_consumer_flags} -P ${PROJECT_SOURCE_DIR}/test/package/consumer.cmake)
set_tests_properties(installed_program package_consumer PROPERTIES RESOURCE_LOCK install_tree)
if(NOT TEBVS_SANITIZE)
  set_tests_properties(consumer_install PROPERTIES RESOURCE_LOCK install_tree)
endif()

# docs/api.md's code, one program: compiled against the public headers (as <tebvs/...>)
# and run.
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/api_doc_examples.cc
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/extract_cpp_blocks.py
          ${PROJECT_SOURCE_DIR}/docs/api.md ${PROJECT_BINARY_DIR}/api_doc_examples.cc
  DEPENDS ${PROJECT_SOURCE_DIR}/docs/api.md ${PROJECT_SOURCE_DIR}/scripts/extract_cpp_blocks.py)
add_executable(api_doc_examples ${PROJECT_BINARY_DIR}/api_doc_examples.cc)
target_compile_options(api_doc_examples PRIVATE ${TEBVS_WARNINGS})
target_link_libraries(api_doc_examples PRIVATE tebvs Threads::Threads)
add_test(NAME api_doc_examples COMMAND api_doc_examples)

# The API reference builds without a doxygen warning (when doxygen is installed:
# scripts/deps.sh installs it). Once per CI run: not in the sanitizer builds.
if(TEBVS_DOXYGEN AND NOT TEBVS_SANITIZE)
  add_test(NAME doxygen_public_headers
    COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${TEBVS_DOXYGEN} -DDOXYFILE=${PROJECT_BINARY_DIR}/Doxyfile
            -P ${PROJECT_SOURCE_DIR}/test/package/doxygen.cmake)
endif()

# docs/parameters.md is generated from the registry; it must match the program.
add_test(NAME parameters_doc_up_to_date
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/gen_parameters_doc.py
          $<TARGET_FILE:tebvs_app> --check)

# Hardening regression cases (test/hardening/run.sh): hostile and extreme inputs, special
# outputs (devices, FIFOs, symbolic links, inputs), a full disk, concurrent writers.
# Release only: its time limits are set for an optimized build (the library code it reaches runs
# under ASan + UBSan in the fuzzers and the unit tests).
if(NOT TEBVS_SANITIZE)
add_test(NAME hardening_cases
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/hardening/run.sh $<TARGET_FILE:tebvs_app> ${PROJECT_SOURCE_DIR})
set_tests_properties(hardening_cases PROPERTIES TIMEOUT 900)
endif()
