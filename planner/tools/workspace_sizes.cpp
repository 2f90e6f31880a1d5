// Prints sizeof(Workspace) and sizeof(GameSpec) for every built-in scenario,
// so the memory budget of a target is visible in its build log.
#include <cstdio>

#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/merge.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/workspace.hpp"

namespace {

using namespace vigil::planner;

template <typename Spec>
void row(std::FILE* out, const char* name, const char* scalar) {
  using WS = Workspace<Spec>;
  std::fprintf(out, "%-13s %-6s K=%3d  Workspace %8zu B (%6.1f KiB)  GameSpec %6zu B\n", name,
               scalar, Spec::P::K, sizeof(WS), double(sizeof(WS)) / 1024.0, sizeof(Spec));
}

template <typename Scalar>
void rows(std::FILE* out, const char* scalar) {
  row<scenario::OncomingSpec<Scalar, 100>>(out, "oncoming", scalar);
  row<scenario::OncomingSpec<Scalar, 150>>(out, "oncoming", scalar);
  row<scenario::IntersectionSpec<Scalar, 100>>(out, "intersection", scalar);
  row<scenario::IntersectionSpec<Scalar, 150>>(out, "intersection", scalar);
  row<scenario::MergeSpec<Scalar, 100>>(out, "merge", scalar);
  row<scenario::MergeSpec<Scalar, 150>>(out, "merge", scalar);
}

// issue 2's budget: the intersection game at K = 150 in double.
static_assert(sizeof(Workspace<scenario::IntersectionSpec<double, 150>>) <= 512 * 1024,
              "intersection K=150 double workspace exceeds 512 KiB");

}  // namespace

int main(int argc, char** argv) {
  std::FILE* files[2] = {stdout, argc > 1 ? std::fopen(argv[1], "w") : nullptr};
  for (std::FILE* f : files) {
    if (!f) continue;
    rows<double>(f, "double");
    rows<float>(f, "float");
  }
  if (files[1]) std::fclose(files[1]);
  return 0;
}
