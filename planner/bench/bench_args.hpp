#pragma once
// Command-line pieces shared by the host bench tools.
#include <cstdio>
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

// --help or -h anywhere: the usage on stdout and exit code 0, as the
// project's other tools; a command line that did not parse: the usage on
// stderr and exit code 2. Returns that exit code, or -1 to go on.
inline int usage_exit(int argc, char** argv, bool parsed, const char* usage) {
  bool help = false;
  for (int a = 1; a < argc; ++a)
    help = help || std::strcmp(argv[a], "--help") == 0 || std::strcmp(argv[a], "-h") == 0;
  if (parsed && !help) return -1;
  std::fputs(usage, help ? stdout : stderr);
  return help ? 0 : 2;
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
