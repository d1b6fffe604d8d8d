# Runs doxygen on the build tree's Doxyfile (docs/Doxyfile.in: WARN_AS_ERROR) into a
# temporary folder; fails on any warning or a missing index page.
# cmake -DDOXYGEN=... -DDOXYFILE=... -P doxygen.cmake
execute_process(COMMAND mktemp -d OUTPUT_VARIABLE work OUTPUT_STRIP_TRAILING_WHITESPACE)
execute_process(COMMAND ${CMAKE_COMMAND} -E env TEBVS_DOC_OUT=${work} ${DOXYGEN} ${DOXYFILE}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
set(index_ok FALSE)
if(EXISTS ${work}/html/index.html)
  set(index_ok TRUE)
endif()
file(REMOVE_RECURSE ${work})
if(NOT rc EQUAL 0 OR NOT out STREQUAL "" OR NOT index_ok)
  message(FATAL_ERROR "doxygen (${rc}, index page: ${index_ok}):\n${out}")
endif()
