#pragma once
// How the agents other than the ego drive in SIL (scenarios.md §4). They
// see the world, never the ego's plan. Each returns low-level targets for
// the simulator: a steering angle and a speed for a car, a heading rate and
// a speed for a pedestrian.
#include <cstdint>
#include <string>
#include <vector>

#include "planner/control/lane_bends.hpp"
#include "planner/control/lane_keeping.hpp"
#include "planner/costs/polyline.hpp"

namespace vigil::sim {

enum class Behaviour : std::uint8_t { cooperative, distracted, aggressive, replay, yielding };

bool parse_behaviour(const std::string& text, Behaviour& out);
const char* to_string(Behaviour b);

// yielding (not in scenarios.md §4, which has no agent that gives way):
// cooperative, but while the ego is ahead (within 90 degrees of its
// heading) it slows linearly from v_ref at kYieldFromM to a stop at
// kYieldStopM, rear axle to rear axle (a pedestrian: from its position).
// What the game's cooperative phase assumes of the others; at a crossing
// it is the driver that gives way.
inline constexpr double kYieldFromM = 30.0;
inline constexpr double kYieldStopM = 12.0;

// A distracted driver's lapse: from start_s for duration_s it steers toward
// the ego's side by up to offset_m, then recovers (drawn from the seed).
struct Lapse {
  double start_s = 0, duration_s = 0, offset_m = 0;
};
Lapse draw_lapse(std::uint64_t seed, int agent);

// A recorded path (replay): time-stamped positions and speeds.
struct ReplaySample {
  double t_s, x_m, y_m, v_m_s;
};
// Reads "t,x,y,v" lines (s, m, m, m/s): exactly four comma-separated
// fields, each wholly a finite number, time increasing; a first line none
// of whose fields is a number is a header. False with a message naming the
// file and line.
bool load_replay(const std::string& path, std::vector<ReplaySample>& out, std::string& error);

struct AgentTargets {
  double steer_or_rate;  // car: steering angle (rad); pedestrian: heading rate (rad/s)
  double speed_m_s;
};

struct AgentView {
  double x, y, theta, v, phi;  // phi = 0 for pedestrians
  bool is_car;
  double wheelbase_m = 4.0;    // cars: for the steering into a bend
  double max_steer_rad = 0.6;  // cars: the simulated car's bicycle limit
};

class AgentController {
 public:
  AgentController(Behaviour b, const planner::Polyline<double>& lane, double v_ref_m_s, Lapse lapse,
                  const std::vector<ReplaySample>* replay)
      : behaviour_(b),
        lane_(lane),
        bends_(lane),
        v_ref_(v_ref_m_s),
        lapse_(lapse),
        replay_(replay) {}

  AgentTargets targets(double t_s, const AgentView& self, double ego_x, double ego_y) const;

 private:
  AgentTargets track_point(const AgentView& self, double px, double py, double speed) const;
  Behaviour behaviour_;
  planner::Polyline<double> lane_;
  planner::control::LaneBends<double, planner::Polyline<double>::kMaxPoints> bends_;
  double v_ref_;
  Lapse lapse_;
  const std::vector<ReplaySample>* replay_;
};

}  // namespace vigil::sim
