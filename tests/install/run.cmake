# Installs the build tree into a scratch prefix, then configures, builds and runs the consumers,
# and the installed command line's .vdb writer, a module found from the executable's folder.
# Called by ctest with -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=...
file(REMOVE_RECURSE ${WORK_DIR})
file(WRITE ${WORK_DIR}/points.txt "0 0 0\n1 0 0\n0 1 0\n0 0 1\n")
foreach(step
    "${CMAKE_COMMAND};--install;${BUILD_DIR};--prefix;${WORK_DIR}/prefix"
    "${CMAKE_COMMAND};-S;${SOURCE_DIR};-B;${WORK_DIR}/build;-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix"
    "${CMAKE_COMMAND};--build;${WORK_DIR}/build"
    "${WORK_DIR}/build/consumer"
    "${WORK_DIR}/build/mesher"
    "${WORK_DIR}/build/delaunay"
    "${WORK_DIR}/prefix/bin/cdfmesh;field;--dim;3;--points;${WORK_DIR}/points.txt;--min-leaf;0.1;--levels;0.2;--out-leaves;${WORK_DIR}/leaves.csv;--out-vdb;${WORK_DIR}/field.vdb")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${step}\n${out}\n${err}")
  endif()
endforeach()
if(NOT EXISTS ${WORK_DIR}/field.vdb)
  message(FATAL_ERROR "the installed cdfmesh wrote no .vdb")
endif()
message(STATUS "consumer, mesher and delaunay ran; the installed cdfmesh wrote a .vdb")
