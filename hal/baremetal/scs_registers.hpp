#pragma once
// The Cortex-M7 System Control Space registers the bare-metal backend and
// start-up code touch (ARMv7-M Architecture Reference Manual, B3.2).
#include <cstdint>

namespace vigil::hal::baremetal::scs {

inline volatile std::uint32_t& reg(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

// SysTick
constexpr std::uintptr_t kSystCsr = 0xE000E010;
constexpr std::uintptr_t kSystRvr = 0xE000E014;
constexpr std::uintptr_t kSystCvr = 0xE000E018;
constexpr std::uint32_t kSystCsrEnable = 1u << 0;
constexpr std::uint32_t kSystCsrTickInt = 1u << 1;
constexpr std::uint32_t kSystCsrProcessorClock = 1u << 2;
constexpr std::uint32_t kSystMaxReload = 0x00FFFFFF;

// System control block
constexpr std::uintptr_t kIcsr = 0xE000ED04;
constexpr std::uint32_t kIcsrPendStSet = 1u << 26;
constexpr std::uintptr_t kShpr3 = 0xE000ED20;  // SysTick priority: bits 31..24
constexpr std::uintptr_t kShcsr = 0xE000ED24;
constexpr std::uint32_t kShcsrFaultsEnable =
    (1u << 16) | (1u << 17) | (1u << 18);  // Mem, Bus, Usage
constexpr std::uintptr_t kCfsr = 0xE000ED28;
constexpr std::uintptr_t kHfsr = 0xE000ED2C;
constexpr std::uintptr_t kMmfar = 0xE000ED34;
constexpr std::uintptr_t kCpacr = 0xE000ED88;
constexpr std::uint32_t kCpacrCp10Cp11Full = 0xFu << 20;

// MPU (PMSAv7)
constexpr std::uintptr_t kMpuCtrl = 0xE000ED94;
constexpr std::uintptr_t kMpuRbar = 0xE000ED9C;
constexpr std::uintptr_t kMpuRasr = 0xE000EDA0;
constexpr std::uint32_t kMpuCtrlEnable = 1u << 0;
constexpr std::uint32_t kMpuCtrlPrivDefEna = 1u << 2;
constexpr std::uint32_t kMpuRbarValid = 1u << 4;
constexpr std::uint32_t kMpuRasrEnable = 1u << 0;
constexpr std::uint32_t kMpuRasrExecuteNever = 1u << 28;
// RASR.SIZE encodes a region of 2^(SIZE+1) bytes; AP = 0 is no access.
constexpr std::uint32_t mpu_rasr_size(std::uint32_t log2_bytes) { return (log2_bytes - 1) << 1; }

inline void dsb() { asm volatile("dsb" ::: "memory"); }
inline void isb() { asm volatile("isb" ::: "memory"); }

}  // namespace vigil::hal::baremetal::scs
