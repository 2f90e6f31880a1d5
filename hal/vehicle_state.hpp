#pragma once
// Measured states of every agent in the game, as a sensor stack delivers
// them: one timestamped, possibly invalid state per agent, in the planner's
// state convention for that agent's model (heading from +y; m, rad, m/s).
#include <array>
#include <cstdint>

#include "hal/clock.hpp"

namespace vigil::hal {

inline constexpr int kMaxAgents = 8;
inline constexpr int kMaxAgentStates = 6;  // bicycle6

struct AgentState {
  Micros stamp_us = 0;  // when it was measured
  bool valid = false;   // the source vouches for it
  std::uint8_t dim = 0;
  std::array<double, kMaxAgentStates> x{};
};

struct VehicleStates {
  std::uint8_t count = 0;  // agents present; agent 0 is the ego
  std::array<AgentState, kMaxAgents> agent{};
};

class VehicleStateSource {
 public:
  // Fills out with the newest measurements. False when nothing can be read
  // at all (bus down); per-agent problems are flagged in the states.
  virtual bool read(VehicleStates& out) = 0;

 protected:
  ~VehicleStateSource() = default;
};

}  // namespace vigil::hal
