// The bodies every plan must keep apart from the others' benign prediction
// (firmware/body_clearance.hpp): footprints, the stopping horizon, and
// hand-made ego paths against the intersection's left turner and
// pedestrian and the oncoming car.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/body_clearance.hpp"
#include "planner/control/benign_prediction.hpp"
#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/workspace.hpp"

namespace vigil::test {
namespace {

using firmware::BodyGeometry;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec4 = Eigen::Matrix<double, 4, 1>;

Vec6 car_at(double x_m, double y_m, double heading_rad) {
  Vec6 s = Vec6::Zero();
  s << x_m, y_m, heading_rad, 0, 0, 0;
  return s;
}

TEST(BodyClearance, CarFootprintCoversTheBox) {
  const firmware::Footprint f = firmware::car_footprint(BodyGeometry{});
  ASSERT_EQ(f.count, 3);
  // The box's corners (0.3 m behind the rear axle to 4.3 m ahead, 0.9 m
  // either side) lie inside some circle.
  for (double along : {-0.3, 4.3})
    for (double side : {-0.9, 0.9}) {
      double nearest = 1e9;
      for (int c = 0; c < 3; ++c)
        nearest = std::min(nearest, std::hypot(along - f.along_m[c], side));
      EXPECT_LE(nearest, f.radius_m + 1e-12) << along << ", " << side;
    }
}

TEST(BodyClearance, GapIsBetweenBodiesNotReferencePoints) {
  const BodyGeometry g;
  const auto car = firmware::car_footprint(g);
  // Nose to nose on one line, rear axles 8.7 m apart: the noses are 0.1 m
  // apart (4.3 + 4.3 = 8.6), so the circles (which bulge past the box's
  // ends at its corners' radius) overlap.
  EXPECT_LT(firmware::footprint_gap_m(car_at(0, 0, 0), 0, car, car_at(0, 8.7, M_PI), 0, car), 0.0);
  // Side by side 4 m apart, same heading: 4 - 2 radii.
  const double side = firmware::footprint_gap_m(car_at(0, 0, 0), 0, car, car_at(4, 0, 0), 0, car);
  EXPECT_NEAR(side, 4.0 - 2 * car.radius_m, 1e-12);
  // A pedestrian 3 m in front of the nose.
  const auto ped = firmware::pedestrian_footprint(g);
  Vec4 p;
  p << 0, 7.3, 0, 0;
  EXPECT_GT(firmware::footprint_gap_m(car_at(0, 0, 0), 0, car, p, 0, ped), 2.0);
  EXPECT_LT(firmware::footprint_gap_m(car_at(0, 0, 0), 0, car, p, 0, ped), 3.0);
}

TEST(BodyClearance, StoppingHorizonGrowsWithSpeed) {
  const firmware::LoopConfig c;
  // 6 cycles of 0.1 s, the 0.3 s ramp to 3 m/s², then v / 3 m/s².
  EXPECT_NEAR(firmware::stopping_horizon_s(c, 0.0), 0.9, 1e-12);
  EXPECT_NEAR(firmware::stopping_horizon_s(c, 8.1), 0.9 + 2.7, 1e-12);
  EXPECT_NEAR(firmware::stopping_horizon_s(c, -1.0), 0.9, 1e-12);
}

template <typename Spec>
using Traj = planner::Trajectory<typename Spec::P>;

// The ego from its x0 along its heading (+y) at a constant speed.
template <typename Spec>
void straight_on(const Spec& spec, double speed_m_s, Traj<Spec>& plan) {
  for (int k = 0; k <= Spec::P::K; ++k) {
    plan.x[k] = spec.x0;
    plan.x[k](1) = spec.x0(1) + speed_m_s * spec.dt_s * k;
  }
}

template <typename Spec>
bool apart(const Spec& spec, const Traj<Spec>& plan, int steps) {
  static Traj<Spec> prediction;
  planner::control::predict_benign(spec, Spec::P::K, 0.0, prediction);
  return firmware::bodies_stay_apart<typename Spec::P>(plan, prediction, steps, BodyGeometry{},
                                                       0.5);
}

// The intersection from 16 m before the pedestrian's crossing at 8 m/s: the
// pedestrian, walking on at 2.1 m/s, is in the ego's lane when it gets
// there. Standing still keeps clear.
TEST(BodyClearance, DrivingIntoAWalkingPedestriansPathIsRefused) {
  auto spec = planner::scenario::intersection<double, 150>(0);
  spec.x0(1) = 0.0;                       // the ego at y = 0
  spec.x0.segment<2>(6) << 400.0, 400.0;  // the left turner out of reach
  spec.x0(12) = -6.0;                     // the pedestrian 4 m left of the ego's lane
  static Traj<decltype(spec)> plan;
  straight_on(spec, 8.0, plan);
  EXPECT_FALSE(apart(spec, plan, 30));
  // Seen within 1 s: still far apart.
  EXPECT_TRUE(apart(spec, plan, 10));
  straight_on(spec, 0.0, plan);
  EXPECT_TRUE(apart(spec, plan, 30));
}

// Oncoming: the lanes' centre lines are 3 m apart, so holding the lane
// centre past the other car keeping its own leaves the bodies 0.64 m
// apart (3 - 2 x 1.18), outside the 0.5 m margin: no refusal, where the
// benign-clearance check's 5 m refuses it. Half a metre toward the other
// lane (0.14 m) is refused.
TEST(BodyClearance, PassingInTheNextLaneKeepsBodiesApart) {
  auto spec = planner::scenario::oncoming<double, 150>(0);
  spec.x0(1) = -15.0;
  spec.x0(7) = 15.0;
  static Traj<decltype(spec)> plan;
  straight_on(spec, 3.0, plan);
  EXPECT_TRUE(apart(spec, plan, 100));
  for (int k = 1; k <= 150; ++k) plan.x[k](0) = spec.x0(0) - 0.5;
  EXPECT_FALSE(apart(spec, plan, 100));
}

// Already closer than the margin (0.42 m: 2 m beside the other car's line,
// just past it): the plan may not come closer; driving on, they part.
TEST(BodyClearance, AlreadyCloseMayNotComeCloser) {
  auto spec = planner::scenario::oncoming<double, 150>(0);
  spec.x0(0) = spec.x0(6) + 2.0;
  spec.x0(1) = 0.0;
  spec.x0(7) = -1.0;
  static Traj<decltype(spec)> plan;
  straight_on(spec, 3.0, plan);
  EXPECT_TRUE(apart(spec, plan, 30));
  straight_on(spec, -4.0, plan);  // reversing after it, faster than it drives away
  EXPECT_FALSE(apart(spec, plan, 30));
}

}  // namespace
}  // namespace vigil::test
