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

// --help or -h anywhere: the tool prints its usage on stdout and exits 0,
// as the project's other tools do; a bad command line prints it on stderr
// and exits 2.
inline bool asks_for_help(int argc, char** argv) {
  for (int a = 1; a < argc; ++a)
    if (std::strcmp(argv[a], "--help") == 0 || std::strcmp(argv[a], "-h") == 0) return true;
  return false;
}

constexpr double kHorizonS = 15.0;  // K = 150 steps of 0.1 s: no window reaches past it

enum class Option { other, taken, bad };

// The options the walking tools share: --scenario NAME (a known game) and
// --t-adv S (0 <= S <= the horizon). Reads argv[a] if it is one of them and
// has a value, moving a onto the value.
inline Option game_option(int argc, char** argv, int& a, const char*& game, double& t_adv_s) {
  if (a + 1 >= argc) return Option::other;
  if (std::strcmp(argv[a], "--scenario") == 0) {
    game = argv[++a];
    return known_game(game) ? Option::taken : Option::bad;
  }
  if (std::strcmp(argv[a], "--t-adv") == 0) {
    const bool ok = parse_nonnegative(argv[++a], t_adv_s) && t_adv_s <= kHorizonS;
    return ok ? Option::taken : Option::bad;
  }
  return Option::other;
}

}  // namespace vigil::planner
