# Installs the build tree to a temporary prefix, checks that the installed
# headers include only the standard library and each other as "tebvs/...",
# then configures, builds and runs test/consumer against the package (its own
# core/options.h and nlohmann/json.hpp on its include path).
# cmake -DBUILD_DIR=... -DSOURCE_DIR=... [-DCXX_FLAGS=...] -P consumer.cmake
include(${CMAKE_CURRENT_LIST_DIR}/run_helpers.cmake)
set(prefix ${work}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# The installed headers: every quoted include names an installed "tebvs/..." header.
file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/*.h)
set(problems "")
foreach(h IN LISTS headers)
  if(NOT h MATCHES "^tebvs/")
    string(APPEND problems "  ${h}: outside include/tebvs\n")
  endif()
  file(STRINGS ${prefix}/include/${h} includes REGEX "^#include \"")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^#include \"([^\"]*)\".*" "\\1" inc "${line}")
    if(NOT inc MATCHES "^tebvs/" OR NOT EXISTS ${prefix}/include/${inc})
      string(APPEND problems "  ${h}: #include \"${inc}\"\n")
    endif()
  endforeach()
endforeach()
foreach(internal tebvs/costs tebvs/teb/teb_problem.h tebvs/teb/round_solver.h
        tebvs/teb/banded_lm.h tebvs/teb/dt_manifold.h tebvs/admm/admm_coordinator.h
        tebvs/core/strict_json.h)
  if(EXISTS ${prefix}/include/${internal})
    string(APPEND problems "  ${internal}: an internal header is installed\n")
  endif()
endforeach()
if(NOT problems STREQUAL "")
  file(REMOVE_RECURSE ${work})
  message(FATAL_ERROR "installed headers:\n${problems}")
endif()

set(flags "")
if(CXX_FLAGS)
  set(flags "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CXX_FLAGS}")
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/test/consumer -B ${work}/build -G Ninja
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release ${flags})
run(${CMAKE_COMMAND} --build ${work}/build)
run(${work}/build/package_consumer)
file(REMOVE_RECURSE ${work})
message(STATUS "package_consumer said:\n${last_output}")
