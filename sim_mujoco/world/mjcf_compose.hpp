#pragma once
// Text assembly of a world's MJCF from the model templates in
// sim_mujoco/models/: road.xml once, car.xml per car, pedestrian.xml per
// pedestrian (each with its name prefix and initial pose), and the lane
// markings. One self-contained document, so MuJoCo's error line numbers
// refer to it and map back to the template they came from.
#include <string>
#include <vector>

#include "sim_mujoco/world/world_spec.hpp"

namespace vigil::sim {

inline constexpr const char* kRoadFile = "road.xml";
inline constexpr const char* kCarFile = "car.xml";
inline constexpr const char* kPedestrianFile = "pedestrian.xml";

// Lines [first_line, first_line + line_count) of the composed text are
// lines file_first_line... of `file` (1-based, as MuJoCo counts).
struct MjcfSource {
  int first_line;
  int line_count;
  std::string file;
  int file_first_line;
  std::string instance;  // "car 'ego'", "" for the road
};

struct ComposedMjcf {
  std::string text;
  std::vector<MjcfSource> sources;

  // "car.xml line 12 (car 'ego')" for a line of `text`; lines no template
  // gave are "line N of the generated world MJCF".
  std::string where(int line) const;
};

// False with a message naming the directory, file, line or spec entry at
// fault: missing models directory or template, names that are empty, not
// [A-Za-z0-9_]+ or repeated, non-finite numbers, a marking of < 2 points,
// a placeholder the composer does not know.
bool compose_mjcf(const WorldSpec& spec, const std::string& models_dir, ComposedMjcf& out,
                  std::string& error);

// The source of the first line number in a MuJoCo load error ("... line
// 57", "line = 57", "Line number=57"), or "" when it names none.
std::string locate_mujoco_error(const ComposedMjcf& mjcf, const std::string& mujoco_error);

}  // namespace vigil::sim
