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

# One library with the layers as folders: core/ costs/ collision/ teb/ admm/ sim/.
# Cost terms are one translation unit each so the two cores compile autodiff in parallel.
file(GLOB TEBVS_CORE_SOURCES CONFIGURE_DEPENDS core/*.cc)
file(GLOB TEBVS_COSTS_SOURCES CONFIGURE_DEPENDS costs/*.cc)
file(GLOB TEBVS_COLLISION_SOURCES CONFIGURE_DEPENDS collision/*.cc)
file(GLOB TEBVS_TEB_SOURCES CONFIGURE_DEPENDS teb/*.cc)
file(GLOB TEBVS_ADMM_SOURCES CONFIGURE_DEPENDS admm/*.cc)
file(GLOB TEBVS_SIM_SOURCES CONFIGURE_DEPENDS sim/*.cc)
add_library(tebvs SHARED ${TEBVS_CORE_SOURCES} ${TEBVS_COSTS_SOURCES} ${TEBVS_COLLISION_SOURCES}
            ${TEBVS_TEB_SOURCES} ${TEBVS_ADMM_SOURCES} ${TEBVS_SIM_SOURCES})
add_library(tebvs::tebvs ALIAS tebvs)
target_compile_options(tebvs PRIVATE ${TEBVS_WARNINGS})
target_include_directories(tebvs PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tebvs>)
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
set_target_properties(tebvs_app PROPERTIES OUTPUT_NAME tebvs)
target_compile_options(tebvs_app PRIVATE ${TEBVS_WARNINGS})
target_link_libraries(tebvs_app PRIVATE tebvs_cli)

install(TARGETS tebvs tebvs_app EXPORT tebvsTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(layer core costs collision teb admm sim)
  # Headers that include Ceres are internal: public headers use only the standard library.
  install(DIRECTORY ${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tebvs/${layer}
    FILES_MATCHING PATTERN "*.h"
    PATTERN "constraint_forms.h" EXCLUDE PATTERN "teb_problem.h" EXCLUDE
    PATTERN "dt_manifold.h" EXCLUDE PATTERN "teb_problem.h" EXCLUDE
    PATTERN "round_solver.h" EXCLUDE PATTERN "admm_coordinator.h" EXCLUDE)
endforeach()
install(FILES tebvs.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tebvs)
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
