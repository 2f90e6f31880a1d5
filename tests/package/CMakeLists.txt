# The installed package seen from a project of its own (consumer/): this
# build installed into a prefix under the build tree, then the consumer
# configured against it with this build's compiler and toolchain file, built
# and run (under this target's emulator when cross-compiling). On bare metal
# it is compiled only: an image needs start-up code and a linker script,
# which stay in this repository (toolchain/cortex-m7/).
# Not under the sanitizers: their runtime is in every object of that build,
# and an outside project links none of it.
if(VIGIL_SANITIZE)
  return()
endif()
string(REPLACE ";" "|" emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(run OFF)
else()
  set(run ON)
endif()
add_test(NAME vigil-package-consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
    -DPACKAGE_DIR=${VIGIL_INSTALL_CMAKEDIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DTOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}
    -DEMULATOR=${emulator}
    -DRUN=${run}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(vigil-package-consumer PROPERTIES LABELS package TIMEOUT 900)
