#include "sim_mujoco/world/mjcf_compose.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sim_mujoco/world/heading.hpp"

namespace vigil::sim {
namespace {

// Lane lines: 12 cm wide, 2 mm proud of the road so they draw above it.
constexpr double kMarkingHalfWidth_m = 0.06;
constexpr double kMarkingHalfHeight_m = 0.002;

int count_lines(const std::string& s, std::size_t end) {
  return 1 + static_cast<int>(std::count(s.begin(), s.begin() + static_cast<long>(end), '\n'));
}

// 12 significant digits: exact to well under a micrometre on a 1 km road,
// and short enough to read in the viewer's file.
std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

bool read_text(const std::filesystem::path& path, std::string& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot read model file '" + path.string() + "'";
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

// The text between <mujoco ...> and </mujoco> (comments and the XML
// declaration before it skipped), and the file line it starts on.
bool inner_of_mujoco(const std::string& text, const std::string& file, std::string& inner,
                     int& first_line, std::string& error) {
  std::size_t pos = 0;
  while ((pos = text.find('<', pos)) != std::string::npos) {
    if (text.compare(pos, 4, "<!--") == 0) {
      pos = text.find("-->", pos);
    } else if (text.compare(pos, 2, "<?") == 0) {
      pos = text.find("?>", pos);
    } else {
      break;
    }
    if (pos == std::string::npos) break;
  }
  const bool opens =
      pos != std::string::npos && text.compare(pos, 7, "<mujoco") == 0 && pos + 7 < text.size() &&
      (text[pos + 7] == '>' || std::isspace(static_cast<unsigned char>(text[pos + 7])));
  if (!opens) {
    error = file + ": the first element is not <mujoco>";
    return false;
  }
  const std::size_t begin = text.find('>', pos);
  const std::size_t end = text.rfind("</mujoco>");
  if (begin == std::string::npos || end == std::string::npos || end < begin) {
    error = file + ": no closing </mujoco>";
    return false;
  }
  inner = text.substr(begin + 1, end - begin - 1);
  first_line = count_lines(text, begin + 1);
  return true;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t pos = 0; (pos = s.find(from, pos)) != std::string::npos; pos += to.size()) {
    s.replace(pos, from.size(), to);
  }
}

struct Placement {
  std::string prefix;
  double x_m, y_m, theta_rad;
};

bool instantiate(std::string& inner, int first_line, const std::string& file, const Placement& p,
                 std::string& error) {
  replace_all(inner, "{prefix}", p.prefix);
  replace_all(inner, "{x_m}", num(p.x_m));
  replace_all(inner, "{y_m}", num(p.y_m));
  replace_all(inner, "{yaw_rad}", num(wrap_pi_rad(yaw_from_theta_rad(p.theta_rad))));
  const std::size_t open = inner.find('{');
  if (open != std::string::npos) {
    const std::size_t close = inner.find('}', open);
    error = file + " line " + std::to_string(first_line + count_lines(inner, open) - 1) +
            ": unknown placeholder '" +
            inner.substr(open, close == std::string::npos ? 20 : close - open + 1) +
            "' (known: {prefix} {x_m} {y_m} {yaw_rad})";
    return false;
  }
  return true;
}

bool valid_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

bool all_finite(const double* x, int n) {
  return std::all_of(x, x + n, [](double v) { return std::isfinite(v); });
}

bool check_spec(const WorldSpec& spec, std::string& error) {
  if (!(spec.timestep_s > 0) || !std::isfinite(spec.timestep_s)) {
    error = "timestep_s must be a positive finite number, got " + num(spec.timestep_s);
    return false;
  }
  std::set<std::string> names;
  auto check = [&](const std::string& kind, const std::string& name, const double* x, int n) {
    if (!valid_name(name)) {
      error = kind + " name '" + name + "' must be non-empty [A-Za-z0-9_]";
    } else if (!names.insert(name).second) {
      error = kind + " name '" + name + "' is used twice";
    } else if (!all_finite(x, n)) {
      error = kind + " '" + name + "': initial state is not finite";
    } else {
      return true;
    }
    return false;
  };
  for (const CarSpec& c : spec.cars) {
    if (!check("car", c.name, c.x0, 6)) return false;
  }
  for (const PedestrianSpec& p : spec.pedestrians) {
    if (!check("pedestrian", p.name, p.x0, 4)) return false;
  }
  for (std::size_t i = 0; i < spec.markings.size(); ++i) {
    const auto& pts = spec.markings[i].points;
    const bool finite =
        std::all_of(pts.begin(), pts.end(), [](const auto& p) { return all_finite(p.data(), 2); });
    if (pts.size() < 2 || !finite) {
      error = "marking " + std::to_string(i) + " needs at least 2 finite points";
      return false;
    }
  }
  return true;
}

// Appends text while recording which lines each template filled.
class Writer {
 public:
  explicit Writer(ComposedMjcf& out) : out_(out) {}
  void line(const std::string& s) { out_.text += s + "\n"; }
  void piece(const std::string& inner, const std::string& file, int file_first_line,
             const std::string& instance) {
    line("  <!-- " + file + (instance.empty() ? "" : ", " + instance) + " -->");
    const int first = count_lines(out_.text, out_.text.size());
    out_.text += inner;
    if (!inner.empty() && inner.back() != '\n') out_.text += '\n';
    out_.sources.push_back(
        {first, count_lines(out_.text, out_.text.size()) - first, file, file_first_line, instance});
  }

 private:
  ComposedMjcf& out_;
};

struct Template {
  std::string file;
  std::string inner;
  int first_line = 1;
};

bool load_template(const std::filesystem::path& dir, const char* file, Template& t,
                   std::string& error) {
  std::string text;
  t.file = file;
  return read_text(dir / file, text, error) &&
         inner_of_mujoco(text, (dir / file).string(), t.inner, t.first_line, error);
}

void write_markings(const std::vector<Marking>& markings, Writer& w) {
  if (markings.empty()) return;
  w.line("  <worldbody>");
  for (std::size_t i = 0; i < markings.size(); ++i) {
    const auto& pts = markings[i].points;
    for (std::size_t j = 0; j + 1 < pts.size(); ++j) {
      const double dx = pts[j + 1][0] - pts[j][0], dy = pts[j + 1][1] - pts[j][1];
      const double half_length_m = 0.5 * std::hypot(dx, dy);
      if (half_length_m <= 0) continue;  // repeated point: nothing to draw
      w.line("    <geom name=\"marking" + std::to_string(i) + "_" + std::to_string(j) +
             "\" type=\"box\" size=\"" + num(half_length_m) + " " + num(kMarkingHalfWidth_m) + " " +
             num(kMarkingHalfHeight_m) + "\" pos=\"" + num(pts[j][0] + dx / 2) + " " +
             num(pts[j][1] + dy / 2) + " " + num(kMarkingHalfHeight_m) + "\" euler=\"0 0 " +
             num(std::atan2(dy, dx)) +
             "\" material=\"lane_marking\" contype=\"0\" conaffinity=\"0\"/>");
    }
  }
  w.line("  </worldbody>");
}

}  // namespace

std::string ComposedMjcf::where(int line) const {
  for (const MjcfSource& s : sources) {
    if (line >= s.first_line && line < s.first_line + s.line_count) {
      return s.file + " line " + std::to_string(s.file_first_line + line - s.first_line) +
             (s.instance.empty() ? "" : " (" + s.instance + ")");
    }
  }
  return "line " + std::to_string(line) + " of the generated world MJCF";
}

bool compose_mjcf(const WorldSpec& spec, const std::string& models_dir, ComposedMjcf& out,
                  std::string& error) {
  out = ComposedMjcf{};
  if (!check_spec(spec, error)) return false;
  std::error_code ec;
  if (!std::filesystem::is_directory(models_dir, ec)) {
    error = "models directory '" + models_dir + "' does not exist (expected " + kRoadFile + ", " +
            kCarFile + ", " + kPedestrianFile + " there)";
    return false;
  }
  Template road, car, pedestrian;
  if (!load_template(models_dir, kRoadFile, road, error)) return false;
  if (!spec.cars.empty() && !load_template(models_dir, kCarFile, car, error)) return false;
  if (!spec.pedestrians.empty() && !load_template(models_dir, kPedestrianFile, pedestrian, error)) {
    return false;
  }

  Writer w(out);
  w.line("<!-- A Vigil world composed by vigil::sim::compose_mjcf (sim_mujoco/world) from");
  w.line(
      "     road.xml, car.xml and pedestrian.xml in sim_mujoco/models: edit those, not this. -->");
  w.line("<mujoco model=\"vigil_world\">");
  w.line("  <compiler angle=\"radian\" autolimits=\"true\"/>");
  // Euler (the default): it integrates the joint damping of the steering
  // implicitly, which is all the stiffness this model has.
  w.line("  <option timestep=\"" + num(spec.timestep_s) + "\"/>");
  w.piece(road.inner, road.file, road.first_line, "");
  for (const CarSpec& c : spec.cars) {
    std::string inner = car.inner;
    const Placement p{c.name + "_", c.x0[0], c.x0[1], c.x0[2]};
    if (!instantiate(inner, car.first_line, car.file, p, error)) return false;
    w.piece(inner, car.file, car.first_line, "car '" + c.name + "'");
  }
  for (const PedestrianSpec& ped : spec.pedestrians) {
    std::string inner = pedestrian.inner;
    const Placement p{ped.name + "_", ped.x0[0], ped.x0[1], ped.x0[2]};
    if (!instantiate(inner, pedestrian.first_line, pedestrian.file, p, error)) return false;
    w.piece(inner, pedestrian.file, pedestrian.first_line, "pedestrian '" + ped.name + "'");
  }
  write_markings(spec.markings, w);
  w.line("</mujoco>");
  return true;
}

std::string locate_mujoco_error(const ComposedMjcf& mjcf, const std::string& mujoco_error) {
  // A hand scan, not <regex>: GCC 12 warns inside libstdc++'s regex under
  // the sanitizer build's -O1, and -Werror makes that fatal.
  std::string lower(mujoco_error);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (std::size_t at = lower.find("line"); at != std::string::npos;
       at = lower.find("line", at + 1)) {
    std::size_t i = at + 4;
    if (lower.compare(i, 7, " number") == 0) i += 7;
    while (i < lower.size() && (lower[i] == ' ' || lower[i] == '=')) ++i;
    int line = 0;
    bool digits = false;
    for (; i < lower.size() && std::isdigit(static_cast<unsigned char>(lower[i]));
         ++i, digits = true) {
      line = 10 * line + (lower[i] - '0');
    }
    if (digits) return line > 0 ? mjcf.where(line) : "";
  }
  return "";
}

}  // namespace vigil::sim
