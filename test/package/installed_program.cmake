# Installs the build tree to a temporary prefix and runs the installed program
# with an empty environment (env -i): it must find libtebvs.so.0 through its
# RUNPATH ($ORIGIN/../lib), print its help and solve an example.
# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -P installed_program.cmake
include(${CMAKE_CURRENT_LIST_DIR}/run_helpers.cmake)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${work}/prefix)
run(readelf -d ${work}/prefix/bin/tebvs)
if(NOT last_output MATCHES "RUNPATH[^\n]*\\$ORIGIN/\\.\\./lib")
  file(REMOVE_RECURSE ${work})
  message(FATAL_ERROR "bin/tebvs has no RUNPATH $ORIGIN/../lib:\n${last_output}")
endif()
run(env -i ${work}/prefix/bin/tebvs --help)
if(NOT last_output MATCHES "max_vel_x")
  file(REMOVE_RECURSE ${work})
  message(FATAL_ERROR "tebvs --help printed no parameters:\n${last_output}")
endif()
run(env -i ${work}/prefix/bin/tebvs solve ${SOURCE_DIR}/examples/straight.json
    --out ${work}/result.json)
file(READ ${work}/result.json result)
file(REMOVE_RECURSE ${work})
if(NOT result MATCHES "\"trajectory\"")
  message(FATAL_ERROR "the installed tebvs solve wrote no trajectory")
endif()
