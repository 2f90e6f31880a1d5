# vigil_m7_image(<target> [ALLOW_HEAP] <source>...)
#
# A bare-metal image <target>.elf for QEMU's mps2-an500: the sources plus
# start-up code and linker script (both here), linked against
# vigil_hal_baremetal. Every image gets, after linking:
#   ${CMAKE_BINARY_DIR}/size-<target>.txt   arm-none-eabi-size
#   ${CMAKE_BINARY_DIR}/stack-<target>.txt  largest static frames (.su)
#   <target>.map next to the image
# and, unless ALLOW_HEAP, two heap gates: malloc/free/calloc/realloc are
# --wrap'ed to symbols nobody defines (a use is a link error), and
# check-no-heap.sh fails the build if the image links any allocator.
# ALLOW_HEAP exists only for the tests that prove the gates catch one.
#
# Included from hal/baremetal/CMakeLists.txt, so every directory after
# hal/ (firmware/, tests/) can call it.

get_filename_component(vigil_arm_bin_dir ${CMAKE_CXX_COMPILER} DIRECTORY)
find_program(VIGIL_ARM_SIZE arm-none-eabi-size HINTS ${vigil_arm_bin_dir} REQUIRED)

function(vigil_m7_image target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "ALLOW_HEAP" "" "")
  set(m7_dir ${PROJECT_SOURCE_DIR}/toolchain/cortex-m7)
  set(script ${m7_dir}/mps2_an500.ld)

  add_executable(${target} ${arg_UNPARSED_ARGUMENTS} ${m7_dir}/startup.cpp)
  set_target_properties(${target} PROPERTIES SUFFIX .elf LINK_DEPENDS ${script})
  target_link_libraries(${target} PRIVATE vigil_hal_baremetal vigil_warnings)
  target_compile_options(${target} PRIVATE -fstack-usage)
  # -nostartfiles: startup.cpp replaces crt0. nosys: newlib's system
  # calls as stubs, none of which an image calls.
  target_link_options(${target} PRIVATE
    -nostartfiles --specs=nano.specs --specs=nosys.specs
    -T${script} -Wl,--gc-sections
    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${target}.map)

  if(NOT arg_ALLOW_HEAP)
    target_link_options(${target} PRIVATE -Wl,--wrap=malloc,--wrap=free,--wrap=calloc,--wrap=realloc)
    add_custom_command(TARGET ${target} POST_BUILD
      COMMAND ${PROJECT_SOURCE_DIR}/toolchain/check-no-heap.sh ${CMAKE_NM} $<TARGET_FILE:${target}>
      VERBATIM)
  endif()

  set(hal_objects $<TARGET_PROPERTY:vigil_hal_baremetal,BINARY_DIR>/CMakeFiles/vigil_hal_baremetal.dir)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND sh -c "\"$0\" \"$1\" | tee \"$2\"" ${VIGIL_ARM_SIZE} $<TARGET_FILE:${target}>
            ${CMAKE_BINARY_DIR}/size-${target}.txt
    COMMAND ${PROJECT_SOURCE_DIR}/toolchain/stack-usage.sh ${CMAKE_BINARY_DIR}/stack-${target}.txt
            ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/${target}.dir ${hal_objects}
    COMMENT "Size and largest stack frames of ${target}"
    VERBATIM)
endfunction()
