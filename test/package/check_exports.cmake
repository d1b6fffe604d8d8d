# Fails unless every defined dynamic symbol of libtebvs.so is in namespace tebvs
# (functions, variables, their typeinfo, vtables and thunks): cmake/tebvs.map
# hides the Ceres, Eigen, FCL, nlohmann_json, yaml-cpp and standard-library code
# the library contains. Run as cmake -DLIBRARY=... -P check_exports.cmake.
execute_process(COMMAND nm -D --defined-only -C ${LIBRARY}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed (${rc}): ${err}")
endif()
string(REPLACE "\n" ";" lines "${out}")
set(count 0)
set(bad "")
foreach(line IN LISTS lines)
  if(line STREQUAL "")
    continue()
  endif()
  # "ADDRESS TYPE NAME" (absolute symbols may lack an address).
  string(REGEX REPLACE "^[0-9a-fA-F]* *[A-Za-z] " "" name "${line}")
  math(EXPR count "${count} + 1")
  if(name MATCHES "^(tebvs::|typeinfo for tebvs::|typeinfo name for tebvs::|vtable for tebvs::|VTT for tebvs::|non-virtual thunk to tebvs::|virtual thunk to tebvs::)")
    continue()
  endif()
  # The ELF markers a shared library may carry.
  if(name MATCHES "^(_init|_fini|_edata|_end|__bss_start)$")
    continue()
  endif()
  string(APPEND bad "  ${line}\n")
endforeach()
if(count EQUAL 0)
  message(FATAL_ERROR "${LIBRARY} exports no symbols at all")
endif()
if(NOT bad STREQUAL "")
  message(FATAL_ERROR "${LIBRARY} exports symbols outside namespace tebvs:\n${bad}")
endif()
message(STATUS "${count} exported symbols, all in namespace tebvs")
