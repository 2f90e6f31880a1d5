// The clearance an unconverged plan must keep from the others' benign
// prediction (firmware/benign_clearance.hpp), on hand-made ego paths in the
// oncoming game: the other car keeps its lane (x = -1.5 m) driving -y.
#include <gtest/gtest.h>

#include "firmware/benign_clearance.hpp"
#include "planner/control/benign_prediction.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/workspace.hpp"

namespace vigil::test {
namespace {

using Spec = planner::scenario::OncomingSpec<double, 150>;
using Traj = planner::Trajectory<Spec::P>;

// The ego from its x0 at constant speed along +y, its x moving linearly
// from x0 to x_end_m over `steps`, then held.
void straight_path(const Spec& spec, double speed_m_s, double x_end_m, int steps, Traj& plan) {
  for (int k = 0; k <= Spec::P::K; ++k) {
    plan.x[k] = spec.x0;
    const double f = k < steps ? double(k) / steps : 1.0;
    plan.x[k](0) = spec.x0(0) + f * (x_end_m - spec.x0(0));
    plan.x[k](1) = spec.x0(1) + speed_m_s * spec.dt_s * k;
  }
}

// The check as the loop runs it: the benign prediction over `steps`, then
// the plan against it.
bool clear(const Spec& spec, const Traj& plan, int steps) {
  static Traj prediction;
  planner::control::predict_benign(spec, std::min(steps, Spec::P::K), 0.0, prediction);
  return firmware::keeps_clear_of_prediction(spec, plan, prediction, steps, 0.05);
}

Spec oncoming_at(double ego_y_m, double other_y_m) {
  Spec spec = planner::scenario::oncoming<double, 150>(0);
  spec.x0(1) = ego_y_m;
  spec.x0(7) = other_y_m;
  return spec;
}

TEST(BenignClearance, KeepingFiveMetresLateralPasses) {
  const Spec spec = oncoming_at(-15.0, 15.0);
  static Traj plan;
  straight_path(spec, 3.0, 3.6, 30, plan);  // 5.1 m from the other lane's centre line
  EXPECT_TRUE(clear(spec, plan, 100));
}

TEST(BenignClearance, HoldingTheLaneCentrePastAnOncomingCarIsRefused) {
  // 3 m lateral at the meeting point, inside the 5 m proximity bound.
  const Spec spec = oncoming_at(-15.0, 15.0);
  static Traj plan;
  straight_path(spec, 3.0, 1.5, 1, plan);
  EXPECT_FALSE(clear(spec, plan, 100));
  // The meeting is 5 s away: a look-ahead of 4 s does not see it.
  EXPECT_TRUE(clear(spec, plan, 40));
}

TEST(BenignClearance, DrivingIntoTheOtherLaneIsRefused) {
  const Spec spec = oncoming_at(-15.0, 15.0);
  static Traj plan;
  straight_path(spec, 6.0, -0.5, 20, plan);  // the SIL's failure: 6 m/s, a metre into the lane
  EXPECT_FALSE(clear(spec, plan, 50));
}

TEST(BenignClearance, AlreadyCloseMayNotComeCloser) {
  // 3.6 m apart and past each other: the bound cannot be met at step 0, so
  // the plan must keep the distance it has. Driving on keeps it (they part).
  const Spec spec = oncoming_at(1.0, -1.0);
  static Traj plan;
  straight_path(spec, 3.0, 1.5, 1, plan);
  EXPECT_TRUE(clear(spec, plan, 50));
  // Reversing after it faster than it drives away (3.1 m/s) does not.
  straight_path(spec, -4.0, 1.5, 1, plan);
  EXPECT_FALSE(clear(spec, plan, 50));
}

TEST(BenignClearance, NoOtherInReachPasses) {
  const Spec spec = oncoming_at(-15.0, 400.0);
  static Traj plan;
  straight_path(spec, 3.0, -1.5, 10, plan);  // in the other lane, nobody there
  EXPECT_TRUE(clear(spec, plan, 150));
}

}  // namespace
}  // namespace vigil::test
