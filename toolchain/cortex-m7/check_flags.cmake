# Stops the configure when the compiler does not generate what the
# Cortex-M7 images need. Those flags are the toolchain file's
# CMAKE_CXX_FLAGS_INIT, and a CMAKE_CXX_FLAGS given on the command line
# replaces them instead of adding to them: -DCMAKE_CXX_FLAGS=-g builds for
# GCC's default ARM7TDMI (the build then fails in the assembler on the
# semihosting bkpt), and one that names -mcpu=cortex-m7 alone builds with
# exceptions on (the heap gate then fails on operator delete) or with
# double precision in soft-float library calls. Asked of the compiler's
# predefined macros, so it holds whatever the flags were spelled as.
include(CheckCXXSourceCompiles)
# Checked on every configure: a cached failure would outlive the fix.
unset(VIGIL_M7_FLAGS_OK CACHE)
set(CMAKE_REQUIRED_QUIET ON)
check_cxx_source_compiles([=[
#if !defined(__ARM_ARCH_7EM__) || !defined(__thumb2__)
#error "not ARMv7E-M in Thumb-2"
#endif
#if !defined(__ARM_FP) || !(__ARM_FP & 0x8) || !defined(__ARM_PCS_VFP)
#error "no hardware double precision with the hard-float ABI"
#endif
#if defined(__cpp_exceptions) || defined(__GXX_RTTI)
#error "exceptions or RTTI on"
#endif
int vigil_m7_flags_ok;
]=] VIGIL_M7_FLAGS_OK)
unset(CMAKE_REQUIRED_QUIET)
if(NOT VIGIL_M7_FLAGS_OK)
  message(FATAL_ERROR
    "CMAKE_CXX_FLAGS lost the Cortex-M7 flags of the toolchain file "
    "(${vigil_m7_cpu_flags} -fno-exceptions -fno-rtti): '${CMAKE_CXX_FLAGS}' given on the "
    "command line replaced them. Give extra flags in CXXFLAGS at the first configure, or in "
    "CMAKE_CXX_FLAGS_<CONFIG>, which add to them.")
endif()
