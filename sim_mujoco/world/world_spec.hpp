#pragma once
// What a simulated world holds, in the planner's conventions (math.md §2):
// positions in m on the road plane, heading theta in rad measured FROM +y
// toward +x (theta = 0 drives north, pi/2 east), steering phi positive to
// the right (clockwise seen from above).
#include <array>
#include <string>
#include <vector>

namespace vigil::sim {

// A bicycle6 car: x0 = (p_x m, p_y m, theta rad, v m/s, phi rad, a m/s^2),
// p the rear-axle midpoint. The name ([A-Za-z0-9_]+) prefixes every MuJoCo
// name of the car ("ego" -> "ego_chassis"). The simulation cannot start
// mid-acceleration: a0 is ignored and the car starts holding v0.
struct CarSpec {
  std::string name;
  double x0[6];
};

// A unicycle4 pedestrian: x0 = (p_x m, p_y m, theta rad, v m/s). It walks
// straight at v0 until commanded otherwise.
struct PedestrianSpec {
  std::string name;
  double x0[4];
};

// A lane line painted on the road, a polyline of (x m, y m) points. Visual
// only: nothing collides with it.
struct Marking {
  std::vector<std::array<double, 2>> points;
};

struct WorldSpec {
  std::vector<CarSpec> cars;
  std::vector<PedestrianSpec> pedestrians;
  std::vector<Marking> markings;
  double timestep_s = 0.002;
};

}  // namespace vigil::sim
