// Reset and exception entry for the Cortex-M7 images (mps2_an500.ld):
// prepares the C++ run-time by hand because -nostartfiles drops newlib's
// crt0, and turns every fault into a line of text and exit code 99 so a
// crashed image fails its ctest at once instead of hanging until timeout.
#include <cstddef>
#include <cstdint>

#include "hal/baremetal/fault_report.hpp"
#include "hal/baremetal/scs_registers.hpp"
#include "hal/baremetal/semihosting.hpp"
#include "hal/baremetal/stack_usage.hpp"

using InitFunction = void (*)();

// Linker-script symbols: only their addresses mean anything.
extern "C" {
extern std::uint32_t __stack_bottom[];
extern std::uint32_t __stack_top[];
extern std::uint32_t __data_start[];
extern std::uint32_t __data_end[];
extern const std::uint32_t __data_load[];
extern std::uint32_t __bss_start[];
extern std::uint32_t __bss_end[];
extern const InitFunction __preinit_array_start[];
extern const InitFunction __preinit_array_end[];
extern const InitFunction __init_array_start[];
extern const InitFunction __init_array_end[];
}

int main(int argc, char** argv);

namespace {

namespace scs = vigil::hal::baremetal::scs;
namespace semihosting = vigil::hal::baremetal::semihosting;

constexpr std::uint32_t kStackPaint = 0x5AFEC0DE;
constexpr int kMaxArgs = 16;
constexpr int kCommandLineBytes = 256;

// Comes first: with -mfloat-abi=hard GCC may use FP registers even in
// integer code (block copies), and every FP instruction faults until
// CP10/CP11 are enabled.
void enable_fpu() {
  scs::reg(scs::kCpacr) = scs::reg(scs::kCpacr) | scs::kCpacrCp10Cp11Full;
  scs::dsb();
  scs::isb();
}

// Everything below the current stack pointer is free at reset. Volatile
// stores keep GCC from turning the loop into a memset call, whose own
// frame would sit in the region being painted.
void paint_stack() {
  std::uint32_t* sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (volatile std::uint32_t* p = __stack_bottom; p < sp; ++p) *p = kStackPaint;
}

void init_memory() {
  const std::uint32_t* from = __data_load;
  for (std::uint32_t* to = __data_start; to < __data_end;) *to++ = *from++;
  for (std::uint32_t* p = __bss_start; p < __bss_end;) *p++ = 0;
}

// The 16 MiB under the stack (reserved space, mps2_an500.ld) as a no-access
// region: an overflow becomes a MemManage fault even when one frame skips
// far past the stack's end. The rest keeps the default map (PRIVDEFENA).
void guard_stack() {
  constexpr std::uint32_t kGuardLog2Bytes = 24;
  const std::uintptr_t guard_base =
      reinterpret_cast<std::uintptr_t>(__stack_bottom) - (std::uintptr_t(1) << kGuardLog2Bytes);
  scs::reg(scs::kMpuRbar) = guard_base | scs::kMpuRbarValid | 0;  // region 0
  scs::reg(scs::kMpuRasr) =
      scs::kMpuRasrExecuteNever | scs::mpu_rasr_size(kGuardLog2Bytes) | scs::kMpuRasrEnable;
  scs::reg(scs::kMpuCtrl) = scs::kMpuCtrlEnable | scs::kMpuCtrlPrivDefEna;
  // MemManage, BusFault and UsageFault get their own names instead of
  // all escalating to HardFault.
  scs::reg(scs::kShcsr) = scs::reg(scs::kShcsr) | scs::kShcsrFaultsEnable;
  scs::dsb();
  scs::isb();
}

void run_static_constructors() {
  for (const InitFunction* f = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (const InitFunction* f = __init_array_start; f < __init_array_end; ++f) (*f)();
}

// QEMU passes "<image> <-append text>"; split on spaces, no quoting.
int command_line_args(char** argv) {
  static char text[kCommandLineBytes];
  int argc = 0;
  if (semihosting::command_line(text, kCommandLineBytes) < 0) return 0;
  for (char* p = text; *p != '\0' && argc < kMaxArgs;) {
    while (*p == ' ') *p++ = '\0';
    if (*p == '\0') break;
    argv[argc++] = p;
    while (*p != '\0' && *p != ' ') ++p;
  }
  return argc;
}

void append(char*& out, const char* text) {
  while (*text != '\0') *out++ = *text++;
}

void append_hex(char*& out, std::uint32_t value) {
  append(out, "0x");
  for (int shift = 28; shift >= 0; shift -= 4) *out++ = "0123456789abcdef"[(value >> shift) & 0xF];
}

constexpr std::uint32_t kNmiException = 2;

const char* exception_name(std::uint32_t number) {
  switch (number) {
    case kNmiException:
      return "NMI";
    case 3:
      return "HardFault";
    case 4:
      return "MemManage";
    case 5:
      return "BusFault";
    case 6:
      return "UsageFault";
    case 11:
      return "SVCall";
    case 14:
      return "PendSV";
    case 15:
      return "SysTick (no handler linked)";
    default:
      return "unexpected interrupt";
  }
}

}  // namespace

extern "C" [[noreturn]] void Reset_Handler() {
  enable_fpu();
  paint_stack();
  init_memory();
  guard_stack();
  run_static_constructors();
  static char* argv[kMaxArgs + 1];
  const int argc = command_line_args(argv);
  semihosting::exit(main(argc, argv));
}

// Without a backend that names it (the CMSDK watchdog), an NMI is reported
// like a fault.
extern "C" [[gnu::weak]] const char* vigil_nmi_reason() noexcept { return nullptr; }

// Entered on the fresh stack top (vigil_fault_entry), so it works even when
// the fault was a stack overflow. `frame` is the exception frame's address
// on the stack it was pushed on; `pc` is its stacked pc, read by the entry
// before this function's own frame could overwrite it, and valid only when
// `pc_known` (the frame lay inside the image's RAM).
extern "C" [[noreturn, gnu::used]] void vigil_report_fault(const std::uint32_t* frame,
                                                           std::uint32_t exception,
                                                           std::uint32_t pc, bool pc_known) {
  static char line[160];
  char* out = line;
  append(out, "vigil: fault: ");
  const char* reason = exception == kNmiException ? vigil_nmi_reason() : nullptr;
  if (reason != nullptr) {
    append(out, reason);
  } else {
    append(out, exception_name(exception));
    append(out, " exception=");
    append_hex(out, exception);
    append(out, " cfsr=");
    append_hex(out, scs::reg(scs::kCfsr));
    append(out, " hfsr=");
    append_hex(out, scs::reg(scs::kHfsr));
  }
  if (pc_known) {
    append(out, " pc=");
    append_hex(out, pc);
  } else if (frame < __stack_bottom) {
    append(out, " (stack overflow)");  // the frame could not be pushed: MPU guard
  }
  append(out, "\n");
  *out = '\0';
  semihosting::write0(line);
  semihosting::exit(semihosting::kFaultExitCode);
}

// Every fault and unexpected exception, the NMI included.
// The exception frame is on the stack the interrupted code ran on:
// EXC_RETURN bit 2 (in LR) set means the process stack, clear the main
// stack. Its stacked pc (word 6, in the basic and the FP frame alike) is
// read first, and only from a frame inside the image's RAM (the main stack
// at its bottom, then .data and .bss, where a process stack would live):
// below it is the MPU guard a stack overflow runs into. Then it restarts on
// the stack top, as the interrupted code may have run the stack out (the
// report's own frame there may overwrite the exception frame), and reports
// with the exception number from IPSR.
extern "C" [[gnu::naked]] void vigil_fault_entry() {
  asm volatile(
      "tst lr, #4\n"
      "ite eq\n"
      "mrseq r0, msp\n"
      "mrsne r0, psp\n"
      "mrs r1, ipsr\n"
      "movs r3, #0\n"  // pc_known
      "ldr r2, =__stack_bottom\n"
      "cmp r0, r2\n"
      "blo 1f\n"
      "ldr r2, =__bss_end - 32\n"
      "cmp r0, r2\n"
      "bhi 1f\n"
      "ldr r2, [r0, #24]\n"
      "movs r3, #1\n"
      "1:\n"
      "ldr ip, =__stack_top\n"
      "mov sp, ip\n"
      "b vigil_report_fault\n"
      ".ltorg\n");
}

// Weak so a backend (hal/baremetal/systick_clock.cpp) replaces them.
extern "C" void NMI_Handler() noexcept __attribute__((weak, alias("vigil_fault_entry")));
extern "C" void SVC_Handler() noexcept __attribute__((weak, alias("vigil_fault_entry")));
extern "C" void PendSV_Handler() noexcept __attribute__((weak, alias("vigil_fault_entry")));
extern "C" void SysTick_Handler() noexcept __attribute__((weak, alias("vigil_fault_entry")));

namespace {

using Handler = void (*)();
constexpr int kVectors = 16 + 64;  // the core's exceptions, then device interrupts

// The first word is the initial stack pointer, the rest handler addresses.
// Only address constants: GCC emits the table as data, with no start-up
// code of its own (checked: startup.cpp has no .init_array entry). "used":
// nothing refers to it but the linker script's KEEP.
[[gnu::used, gnu::section(".isr_vector")]] const Handler kVectorTable[kVectors] = {
    reinterpret_cast<Handler>(__stack_top),
    Reset_Handler,
    NMI_Handler,        // reported like a fault, named by vigil_nmi_reason()
    vigil_fault_entry,  // HardFault
    vigil_fault_entry,  // MemManage
    vigil_fault_entry,  // BusFault
    vigil_fault_entry,  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    SVC_Handler,
    vigil_fault_entry,  // DebugMonitor
    nullptr,
    PendSV_Handler,
    SysTick_Handler,
    // Device interrupts: the images enable none. Their vectors stay 0,
    // so one enabled by mistake faults (not Thumb) and is reported.
};

}  // namespace

std::size_t vigil_stack_used_bytes() {
  const std::uint32_t* p = __stack_bottom;
  while (p < __stack_top && *p == kStackPaint) ++p;
  return static_cast<std::size_t>(__stack_top - p) * sizeof(std::uint32_t);
}

std::size_t vigil_stack_size_bytes() {
  return static_cast<std::size_t>(__stack_top - __stack_bottom) * sizeof(std::uint32_t);
}
