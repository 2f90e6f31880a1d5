#pragma once
// Command-line pieces shared by the host bench tools.
#include <cstdlib>
#include <cstring>

namespace vigil::planner {

// A number >= 0 (s, or a weight) and nothing after it.
inline bool parse_nonnegative(const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return *end == '\0' && out >= 0.0;
}

// The built-in games these tools walk: oncoming and intersection.
inline bool known_game(const char* name) {
  return std::strcmp(name, "oncoming") == 0 || std::strcmp(name, "intersection") == 0;
}

}  // namespace vigil::planner
