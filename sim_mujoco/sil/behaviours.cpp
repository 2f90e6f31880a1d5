#include "sim_mujoco/sil/behaviours.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>

namespace vigil::sim {

bool parse_behaviour(const std::string& text, Behaviour& out) {
  static const std::pair<const char*, Behaviour> table[] = {{"cooperative", Behaviour::cooperative},
                                                            {"distracted", Behaviour::distracted},
                                                            {"aggressive", Behaviour::aggressive},
                                                            {"replay", Behaviour::replay},
                                                            {"yielding", Behaviour::yielding}};
  for (const auto& [name, b] : table)
    if (text == name) return out = b, true;
  return false;
}

const char* to_string(Behaviour b) {
  switch (b) {
    case Behaviour::cooperative:
      return "cooperative";
    case Behaviour::distracted:
      return "distracted";
    case Behaviour::aggressive:
      return "aggressive";
    case Behaviour::replay:
      return "replay";
    case Behaviour::yielding:
      return "yielding";
  }
  return "?";
}

Lapse draw_lapse(std::uint64_t seed, int agent) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + std::uint64_t(agent) + 1);
  std::uniform_real_distribution<double> start(1.0, 5.0), duration(1.5, 4.0), offset(1.0, 3.5);
  Lapse l;
  l.start_s = start(rng);
  l.duration_s = duration(rng);
  l.offset_m = offset(rng);
  return l;
}

namespace {

// The columns of a replay line, for messages.
constexpr const char* kReplayColumns[4] = {"t, s", "x, m", "y, m", "v, m/s"};

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields(1);
  for (char c : line) {
    if (c == ',')
      fields.emplace_back();
    else
      fields.back() += c;
  }
  return fields;
}

// A field is a number only if the whole of it (spaces around it aside) is
// one: "3abc" is not 3, and an empty field is not 0.
bool finite_number(const std::string& field, double& out) {
  const std::size_t b = field.find_first_not_of(" \t");
  if (b == std::string::npos) return false;
  const std::string f = field.substr(b, field.find_last_not_of(" \t") - b + 1);
  char* end = nullptr;
  out = std::strtod(f.c_str(), &end);
  return end == f.c_str() + f.size() && std::isfinite(out);
}

}  // namespace

bool load_replay(const std::string& path, std::vector<ReplaySample>& out, std::string& error) {
  std::ifstream in(path);
  if (!in) return error = "cannot open replay file '" + path + "'", false;
  std::string line;
  int number = 0;
  bool first = true;
  out.clear();
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // a file with Windows line ends
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::vector<std::string> fields = split_csv(line);
    double v[4];
    // The first line is a header when none of its fields is a number; one
    // that is partly numbers is a broken data line and reported as one.
    if (first) {
      first = false;
      bool any_number = false;
      for (const std::string& f : fields) any_number = any_number || finite_number(f, v[0]);
      if (!any_number) continue;
    }
    const std::string at = path + ":" + std::to_string(number) + ": ";
    if (fields.size() != 4) {
      error = at + "expected 4 comma-separated fields t,x,y,v (s, m, m, m/s), got " +
              std::to_string(fields.size());
      return false;
    }
    for (int c = 0; c < 4; ++c)
      if (!finite_number(fields[std::size_t(c)], v[c])) {
        error = at + "field " + std::to_string(c + 1) + " (" + kReplayColumns[c] +
                ") is not a finite number: \"" + fields[std::size_t(c)] + "\"";
        return false;
      }
    const ReplaySample s{v[0], v[1], v[2], v[3]};
    if (!out.empty() && !(s.t_s > out.back().t_s)) {
      error = at + "time must increase";
      return false;
    }
    out.push_back(s);
  }
  if (out.size() < 2) return error = path + ": a replay needs at least two samples", false;
  return true;
}

AgentTargets AgentController::track_point(const AgentView& self, double px, double py,
                                          double speed) const {
  // Pure pursuit on a point: heading error to it sets the steering.
  const double desired = std::atan2(px - self.x, py - self.y);  // heading from +y
  const double err = planner::control::wrap_pi(desired - self.theta);
  if (!self.is_car) return {planner::control::clampd(1.5 * err, 1.0), speed};
  return {planner::control::clampd(1.0 * err, 0.5), speed};
}

AgentTargets AgentController::targets(double t_s, const AgentView& self, double ego_x,
                                      double ego_y) const {
  using planner::control::clampd;
  planner::control::LaneError e = planner::control::lane_error(lane_, self.x, self.y, self.theta);
  double speed = v_ref_;
  switch (behaviour_) {
    case Behaviour::aggressive:
      // Heads for the ego for the whole run: worse than the game assumes.
      return track_point(self, ego_x, ego_y, v_ref_);
    case Behaviour::replay: {
      const auto& r = *replay_;
      auto it = std::lower_bound(r.begin(), r.end(), t_s + 1.0,
                                 [](const ReplaySample& s, double t) { return s.t_s < t; });
      const ReplaySample& target = it == r.end() ? r.back() : *it;  // a point 1 s ahead
      auto now = std::lower_bound(r.begin(), r.end(), t_s,
                                  [](const ReplaySample& s, double t) { return s.t_s < t; });
      return track_point(self, target.x_m, target.y_m, now == r.end() ? 0.0 : now->v_m_s);
    }
    case Behaviour::distracted: {
      const double into = t_s - lapse_.start_s;
      if (into > 0 && into < lapse_.duration_s) {
        // Drift toward the ego's side: shift the lane target by a smooth bump.
        const double bump = std::sin(3.141592653589793 * into / lapse_.duration_s);
        const double side_of_ego =
            planner::control::lane_error(lane_, ego_x, ego_y, self.theta).lateral_m > 0 ? 1.0
                                                                                        : -1.0;
        e.lateral_m -= side_of_ego * lapse_.offset_m * bump;
      }
      break;
    }
    case Behaviour::yielding: {
      const double dx = ego_x - self.x, dy = ego_y - self.y;
      const bool ahead = dx * std::sin(self.theta) + dy * std::cos(self.theta) > 0.0;
      const double d = std::hypot(dx, dy);
      if (ahead)
        speed = v_ref_ * std::clamp((d - kYieldStopM) / (kYieldFromM - kYieldStopM), 0.0, 1.0);
      break;
    }
    case Behaviour::cooperative:
      break;
  }
  if (!self.is_car) return {clampd(0.3 * e.lateral_m - 1.5 * e.heading_rad, 1.0), speed};
  // The bend ahead: slow for it, and steer into it a servo lag (0.3 s) early.
  const double s = planner::control::arc_length_m(lane_, self.x, self.y);
  const double into_bend = std::atan(self.wheelbase_m * bends_.curvature_1_m(s + 0.3 * self.v));
  const double steer = into_bend + clampd(0.12 * e.lateral_m - 0.8 * e.heading_rad, 0.3);
  return {clampd(steer, self.max_steer_rad), std::min(speed, bends_.speed_cap_m_s(s, v_ref_))};
}

}  // namespace vigil::sim
