# tebvs: Timed-Elastic-Band trajectory optimization (classic TEB and TEB-VS) on Ceres.
cmake_minimum_required(VERSION 3.16)
project(tebvs VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(TEBVS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TEBVS_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(TEBVS_SHARED_CERES "Link Debian's libceres.so instead of libceres.a (faster links)" ON)
set(TEBVS_SANITIZE "" CACHE STRING
    "Build everything with -fsanitize=VALUE (address,undefined or thread); scripts/sanitize.sh")
option(TEBVS_FUZZ "Build the libFuzzer targets of test/fuzz (clang; test/fuzz/run.sh)" OFF)
if(TEBVS_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(TEBVS_SANITIZE)
  # Any report fails the test that triggered it (no recovery).
  add_compile_options(-fsanitize=${TEBVS_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${TEBVS_SANITIZE})
endif()

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(glog 0.6 REQUIRED CONFIG)
find_package(gflags 2.2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fcl 0.7 REQUIRED)        # target `fcl`; only collision/ includes its headers
find_package(yaml-cpp REQUIRED)       # target `yaml-cpp`; ROS map_server YAML files

# Debian's Ceres::ceres points at the static archive; every executable would then
# link 3.8 MB of Ceres. The shared library sits beside it (see
# ../shared/docs/dependency-notes.md): use it when it exists.
if(TEBVS_SHARED_CERES)
  get_target_property(_ceres_loc Ceres::ceres IMPORTED_LOCATION_RELEASE)
  if(_ceres_loc)
    string(REGEX REPLACE "\\.a$" ".so" _ceres_so "${_ceres_loc}")
    if(EXISTS "${_ceres_so}")
      set_target_properties(Ceres::ceres PROPERTIES IMPORTED_LOCATION_RELEASE "${_ceres_so}")
      message(STATUS "tebvs: linking shared Ceres ${_ceres_so}")
    endif()
  endif()
endif()

set(TEBVS_WARNINGS -Wall -Wextra)
# No floating-point contraction into FMA, whatever -march a user passes: the
# banded LM's kernels are bit for bit the definition's sums in their order,
# two or four entries wide (docs/design.md, "Three more exact steps"); in GNU
# mode GCC would contract by default on an FMA target.
add_compile_options(-ffp-contract=off)

# One library with the layers as folders: core/ costs/ collision/ teb/ admm/
# homotopy/ sim/.
# Cost terms are one translation unit each so the two cores compile autodiff in parallel.
file(GLOB TEBVS_CORE_SOURCES CONFIGURE_DEPENDS core/*.cc)
file(GLOB TEBVS_COSTS_SOURCES CONFIGURE_DEPENDS costs/*.cc)
file(GLOB TEBVS_COLLISION_SOURCES CONFIGURE_DEPENDS collision/*.cc)
file(GLOB TEBVS_TEB_SOURCES CONFIGURE_DEPENDS teb/*.cc)
file(GLOB TEBVS_ADMM_SOURCES CONFIGURE_DEPENDS admm/*.cc)
file(GLOB TEBVS_HOMOTOPY_SOURCES CONFIGURE_DEPENDS homotopy/*.cc)
file(GLOB TEBVS_SIM_SOURCES CONFIGURE_DEPENDS sim/*.cc)
add_library(tebvs SHARED ${TEBVS_CORE_SOURCES} ${TEBVS_COSTS_SOURCES} ${TEBVS_COLLISION_SOURCES}
            ${TEBVS_TEB_SOURCES} ${TEBVS_ADMM_SOURCES} ${TEBVS_HOMOTOPY_SOURCES}
            ${TEBVS_SIM_SOURCES})
add_library(tebvs::tebvs ALIAS tebvs)
target_compile_options(tebvs PRIVATE ${TEBVS_WARNINGS})
# GCC compiles a shared library's exported functions as if another library
# could replace them at load time, so calls between them are never inlined
# (UpdateInequality from the ADMM loop, 717 K calls in two paper runs). No one
# interposes tebvs's symbols; clang assumes this already (docs/design.md,
# "Speed (issue 17)").
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(tebvs PRIVATE -fno-semantic-interposition)
endif()
# Public headers include each other as "tebvs/core/options.h", as installed
# (${CMAKE_INSTALL_INCLUDEDIR}/tebvs/...). In the build tree include/tebvs is a
# symbolic link to the source root, so the same names resolve there; the
# library's own sources and the tests keep including "core/options.h" from the
# source root (docs/design.md, "Installed package").
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/include)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/include/tebvs SYMBOLIC)
target_include_directories(tebvs PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Export namespace tebvs only (cmake/tebvs.map): Ceres, nlohmann_json, yaml-cpp
# and the rest stay inside the library.
target_link_options(tebvs PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/tebvs.map")
set_property(TARGET tebvs APPEND PROPERTY LINK_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/cmake/tebvs.map)
# Public headers include only the standard library; Ceres, Eigen and nlohmann_json stay private.
target_link_libraries(tebvs PRIVATE Ceres::ceres Eigen3::Eigen nlohmann_json::nlohmann_json fcl
                      yaml-cpp)
set_target_properties(tebvs PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

# The program. gflags flags live here and only here.
# apps/ minus main() is a static library, so that test/apps can unit-test it.
file(GLOB TEBVS_APP_SOURCES CONFIGURE_DEPENDS apps/*.cc)
list(REMOVE_ITEM TEBVS_APP_SOURCES ${PROJECT_SOURCE_DIR}/apps/tebvs_main.cc)
add_library(tebvs_cli STATIC ${TEBVS_APP_SOURCES})
target_compile_options(tebvs_cli PRIVATE ${TEBVS_WARNINGS})
target_include_directories(tebvs_cli PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(tebvs_cli PUBLIC tebvs gflags nlohmann_json::nlohmann_json
                      Threads::Threads)
add_executable(tebvs_app apps/tebvs_main.cc)
# Installed, the program finds libtebvs.so.0 beside it with no environment set.
set_target_properties(tebvs_app PROPERTIES OUTPUT_NAME tebvs
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_compile_options(tebvs_app PRIVATE ${TEBVS_WARNINGS})
target_link_libraries(tebvs_app PRIVATE tebvs_cli)

install(TARGETS tebvs tebvs_app EXPORT tebvsTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The public API, installed as ${CMAKE_INSTALL_INCLUDEDIR}/tebvs/<path>: tebvs.h
# and what it includes, plus what a live loop needs (docs/api.md). They include
# only the standard library and each other. Everything else (costs/ returning
# ceres::CostFunction*, teb_problem.h, round_solver.h, banded_lm.h,
# dt_manifold.h, admm_coordinator.h, constraint_forms.h, strict_json.h, ...)
# is internal and not installed. test/public_headers_test.cmake checks the
# list against the includes.
set(TEBVS_PUBLIC_HEADERS
  tebvs.h
  core/band.h core/families.h core/file_io.h core/footprint.h core/geometry.h
  core/json_io.h core/option_table.h core/options.h core/parameters.h core/problem.h
  core/problem_json.h core/result.h core/result_json.h core/scenario.h
  core/se2.h core/status.h core/trajectory.h core/validate.h
  collision/association.h collision/occupancy_map.h collision/scene.h
  teb/command.h teb/planner.h teb/recovery.h teb/violations.h
  admm/admm.h
  homotopy/class_planner.h homotopy/signature.h
  sim/costmap.h sim/laser.h sim/local_planner.h sim/localization.h
  sim/perception.h sim/report.h sim/robot_model.h sim/scenario.h sim/tracker.h
  sim/scenario_json.h sim/simulator.h sim/svg.h)
foreach(header ${TEBVS_PUBLIC_HEADERS})
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tebvs/${dir})
endforeach()
# The API reference (docs/Doxyfile.in): `cmake --build build --target doc` with Debian's
# doxygen; warnings are errors.
find_program(TEBVS_DOXYGEN doxygen)
if(TEBVS_DOXYGEN)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  list(TRANSFORM TEBVS_PUBLIC_HEADERS PREPEND "${PROJECT_SOURCE_DIR}/" OUTPUT_VARIABLE _doc_inputs)
  string(JOIN " " TEBVS_DOXYGEN_INPUT ${_doc_inputs})
  configure_file(docs/Doxyfile.in ${PROJECT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E env TEBVS_DOC_OUT=${PROJECT_BINARY_DIR}/doc
            ${TEBVS_DOXYGEN} ${PROJECT_BINARY_DIR}/Doxyfile
    COMMENT "API reference: ${PROJECT_BINARY_DIR}/doc/html/index.html" VERBATIM)
endif()

install(EXPORT tebvsTargets NAMESPACE tebvs:: FILE tebvsTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tebvs)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/tebvsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tebvsConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tebvs)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tebvsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tebvsConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/tebvsConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tebvs)

if(TEBVS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(TEBVS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TEBVS_FUZZ)
  add_subdirectory(test/fuzz)
endif()
