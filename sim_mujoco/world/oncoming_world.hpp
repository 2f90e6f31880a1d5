#pragma once
// The oncoming scenario (scenarios.md §1) as a world: ego northbound in the
// lane at x = +1.5, the other car southbound at x = -1.5, 3.1 m/s each, on a
// two-lane road (lanes 3 m wide: centre line at x = 0, edges at x = +-3).
// sim_mujoco/models/oncoming.xml is this world composed (tests/sim keeps
// the two equal).
#include "sim_mujoco/world/world_spec.hpp"

namespace vigil::sim {

inline WorldSpec oncoming_world_spec() {
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kRoadHalfLength_m = 150;
  WorldSpec w;
  w.cars = {{"ego", {1.5, -15, 0, 3.1, 0, 0}}, {"oncoming", {-1.5, 15, kPi, 3.1, 0, 0}}};
  for (double x_m : {-3.0, 0.0, 3.0}) {
    w.markings.push_back(Marking{{{x_m, -kRoadHalfLength_m}, {x_m, kRoadHalfLength_m}}});
  }
  return w;
}

}  // namespace vigil::sim
