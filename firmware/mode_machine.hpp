#pragma once
// INIT -> READY -> ACTIVE <-> DEGRADED -> SAFE_STOP. The machine only
// decides; the loop acts on the mode and reports each change.
#include "hal/telemetry.hpp"

namespace vigil::firmware {

enum class CycleOutcome {
  bootstrap,      // INIT's first solve: a guess, not a plan to execute
  fresh_plan,     // a usable plan was released this cycle
  no_plan,        // input rejected or the solve gave nothing usable
  plan_exhausted  // the executed plan has no steps left
};

class ModeMachine {
 public:
  explicit ModeMachine(int max_fallback_cycles) : max_fallback_(max_fallback_cycles) {}

  hal::Mode mode() const { return mode_; }
  int consecutive_fallbacks() const { return fallbacks_; }

  // INIT ends when the loop has its configuration and first valid input.
  hal::Mode initialised() { return mode_ == hal::Mode::init ? (mode_ = hal::Mode::ready) : mode_; }

  hal::Mode step(CycleOutcome outcome) {
    if (mode_ == hal::Mode::safe_stop || mode_ == hal::Mode::init) return mode_;
    if (outcome == CycleOutcome::bootstrap) return mode_;
    if (outcome == CycleOutcome::plan_exhausted) return mode_ = hal::Mode::safe_stop;
    if (outcome == CycleOutcome::fresh_plan) {
      fallbacks_ = 0;
      return mode_ = hal::Mode::active;
    }
    ++fallbacks_;
    // READY has nothing to fall back on; ACTIVE keeps the previous plan.
    if (fallbacks_ > max_fallback_) return mode_ = hal::Mode::safe_stop;
    if (mode_ == hal::Mode::active) mode_ = hal::Mode::degraded;
    return mode_;
  }

  void force_safe_stop() { mode_ = hal::Mode::safe_stop; }

 private:
  hal::Mode mode_ = hal::Mode::init;
  int fallbacks_ = 0;
  int max_fallback_;
};

}  // namespace vigil::firmware
