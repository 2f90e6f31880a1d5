# cmake -P run_consumer.cmake: install BUILD_DIR into WORK_DIR/prefix, then
# configure, build and run CONSUMER_DIR against it (tests/package/CMakeLists.txt).
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "vigil-package-consumer: ${what} failed (${rc}): ${ARGN}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
set(configure ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    -Dvigil_DIR=${WORK_DIR}/prefix/${PACKAGE_DIR})
if(TOOLCHAIN_FILE)
  list(APPEND configure -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN_FILE})
endif()
run("configure" ${configure})
run("build" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
if(RUN)
  string(REPLACE "|" ";" emulator "${EMULATOR}")
  run("run" ${emulator} ${WORK_DIR}/build/vigil-consumer)
endif()
