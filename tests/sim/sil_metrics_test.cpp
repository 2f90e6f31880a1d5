// What a SIL run is judged by (sim_mujoco/sil/sil_metrics.hpp), without a
// world: contact of footprints, progress along a lane, lane departures,
// comfort peaks and the solve-time percentiles.
#include "sim_mujoco/sil/sil_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "planner/control/lane_bends.hpp"

namespace vigil::sim {
namespace {

constexpr double kPi = 3.141592653589793;

// Sizes that binary floating point holds exactly, so that touching boxes
// touch exactly: 4 m x 2 m, centred 1 m ahead of the reference point.
const Footprint kBox{4.0, 2.0, 1.0};

// Heading from +y: 0 faces +y, pi/2 faces +x.
TEST(SilMetrics, BoxesThatCrossOverlapThoughNoCornerIsInTheOther) {
  const double a[3] = {0.0, -1.0, 0.0};      // centre (0, 0), long along y
  const double b[3] = {-1.0, 0.0, kPi / 2};  // centre (0, 0), long along x
  EXPECT_TRUE(boxes_overlap(a, b, kBox));
  EXPECT_TRUE(boxes_overlap(b, a, kBox));
}

TEST(SilMetrics, BoxesTouchingAtACornerCountAsContact) {
  const double a[3] = {0.0, -1.0, 0.0};  // x in [-1, 1], y in [-2, 2]
  const double b[3] = {2.0, 3.0, 0.0};   // x in [1, 3], y in [2, 6]
  EXPECT_TRUE(boxes_overlap(a, b, kBox));
  const double apart[3] = {2.001, 3.0, 0.0};
  EXPECT_FALSE(boxes_overlap(a, apart, kBox));
}

TEST(SilMetrics, BoxesApartDoNotOverlap) {
  const double a[3] = {0.0, -1.0, 0.0};
  const double side_by_side[3] = {2.5, -1.0, 0.0};  // 0.5 m between their sides
  EXPECT_FALSE(boxes_overlap(a, side_by_side, kBox));
  const double nose_to_tail[3] = {0.0, 3.5, 0.0};  // 0.5 m between nose and tail
  EXPECT_FALSE(boxes_overlap(a, nose_to_tail, kBox));
  const double overlapping[3] = {0.0, 2.5, 0.0};  // 0.5 m into it
  EXPECT_TRUE(boxes_overlap(a, overlapping, kBox));
}

// Two boxes at 45 degrees, side by side along their own normal: their
// bounding boxes in x, y overlap, their bodies do not. Only the boxes' own
// axes separate them.
TEST(SilMetrics, RotatedBoxesApartAlongTheirOwnAxisDoNotOverlap) {
  const double h = kPi / 4, nx = std::cos(h), ny = -std::sin(h);  // the boxes' right side
  const double a[3] = {0.0, 0.0, h};
  const double b[3] = {2.2 * nx, 2.2 * ny, h};  // 0.2 m between their long sides
  EXPECT_FALSE(boxes_overlap(a, b, kBox));
  const double c[3] = {1.8 * nx, 1.8 * ny, h};  // 0.2 m into each other
  EXPECT_TRUE(boxes_overlap(a, c, kBox));
}

// A box at 45 degrees off the other's corner, along its own heading: only
// its own long axis separates them (the first box's axes do not), so a check
// on one box's axes alone would call it contact.
TEST(SilMetrics, OnlyTheSecondBoxsAxisSeparatesThem) {
  const double a[3] = {0.0, -1.0, 0.0};  // x in [-1, 1], y in [-2, 2]
  const double h = kPi / 4, ux = std::sin(h), uy = std::cos(h);
  // Along u the first box reaches 3 / sqrt(2) = 2.12 m, the second's centre
  // is d m out, its half length 2 m.
  auto at = [&](double d, double out[3]) {
    out[0] = (d - 1.0) * ux;  // the reference point, 1 m behind the centre
    out[1] = (d - 1.0) * uy;
    out[2] = h;
  };
  double b[3], c[3];
  at(4.3, b);  // 0.18 m apart along u
  at(4.0, c);  // 0.12 m into each other
  EXPECT_FALSE(boxes_overlap(a, b, kBox));
  EXPECT_FALSE(boxes_overlap(b, a, kBox));
  EXPECT_TRUE(boxes_overlap(a, c, kBox));
}

TEST(SilMetrics, PointToBoxIsZeroInsideAndTheDistanceOutside) {
  const double car[3] = {0.0, -1.0, 0.0};  // x in [-1, 1], y in [-2, 2]
  EXPECT_EQ(point_to_box_m(car, 0.5, 1.5, kBox), 0.0);
  EXPECT_DOUBLE_EQ(point_to_box_m(car, 1.5, 0.0, kBox), 0.5);   // beside
  EXPECT_DOUBLE_EQ(point_to_box_m(car, 0.0, -3.0, kBox), 1.0);  // behind
  EXPECT_DOUBLE_EQ(point_to_box_m(car, 4.0, 6.0, kBox), 5.0);   // off a corner: 3, 4, 5
  // Facing +x from (-1, -1), the box is x in [-2, 2], y in [-2, 0].
  const double turned[3] = {-1.0, -1.0, kPi / 2};
  EXPECT_NEAR(point_to_box_m(turned, 2.5, -1.0, kBox), 0.5, 1e-12);
  EXPECT_NEAR(point_to_box_m(turned, 1.0, 0.5, kBox), 0.5, 1e-12);
}

// An L: 10 m up +y, then 20 m along +x.
planner::Polyline<double> bent_lane() {
  planner::Polyline<double> lane;
  lane.points[0] = {0.0, 0.0};
  lane.points[1] = {0.0, 10.0};
  lane.points[2] = {20.0, 10.0};
  lane.count = 3;
  return lane;
}

TEST(SilMetrics, ProgressIsTheArcLengthAlongABentLane) {
  const planner::Polyline<double> lane = bent_lane();
  EXPECT_DOUBLE_EQ(planner::control::arc_length_m(lane, 0.5, 4.0), 4.0);
  EXPECT_DOUBLE_EQ(planner::control::arc_length_m(lane, 7.0, 9.0), 17.0);  // second leg
  const double start[2] = {0.5, 4.0}, end[2] = {7.0, 9.0};
  // Around the corner: 6 + 7 m, not the 7.1 m straight line.
  EXPECT_DOUBLE_EQ(progress_m(lane, start, end), 13.0);
  EXPECT_DOUBLE_EQ(progress_m(lane, end, start), -13.0);
  // Before the lane's first point and past its last, the ends.
  const double before[2] = {0.0, -5.0}, past[2] = {25.0, 10.0};
  EXPECT_DOUBLE_EQ(progress_m(lane, before, past), 30.0);
}

EgoStep step_at(double lateral_m) { return {lateral_m, 2.5, 0.0, 0.0, 4.0, 0.0}; }

TEST(SilMetrics, EachEntryBeyondTheLaneBoundIsOneDeparture) {
  RunMetrics m;
  for (double lateral : {0.0, 2.0, 2.6, 3.0, 2.6, 1.0, -2.4, -2.7, -2.7, 0.0}) {
    record_ego_step(m, step_at(lateral));
  }
  EXPECT_EQ(m.lane_departures, 2);  // out at 2.6 (left), back, out at -2.7 (right)
  EXPECT_FALSE(m.out_of_lane);
  EXPECT_DOUBLE_EQ(m.max_lateral_offset_m, 3.0);
  // On the bound is inside it.
  RunMetrics on;
  record_ego_step(on, step_at(2.5));
  EXPECT_EQ(on.lane_departures, 0);
  // A run that starts outside its lane has departed once.
  RunMetrics outside;
  record_ego_step(outside, step_at(-3.0));
  record_ego_step(outside, step_at(-3.0));
  EXPECT_EQ(outside.lane_departures, 1);
  EXPECT_TRUE(outside.out_of_lane);
}

TEST(SilMetrics, LateralAccelerationIsTheBicycles) {
  // 10 m/s on a 0.1 rad steer with a 4 m wheelbase: 100 tan(0.1) / 4.
  EXPECT_DOUBLE_EQ(lateral_accel_m_s2(10.0, 0.1, 4.0), 25.0 * std::tan(0.1));
  // Half the wheelbase, twice the acceleration.
  EXPECT_DOUBLE_EQ(lateral_accel_m_s2(10.0, 0.1, 2.0), 50.0 * std::tan(0.1));
  EXPECT_DOUBLE_EQ(lateral_accel_m_s2(-10.0, -0.1, 4.0), -25.0 * std::tan(0.1));
}

TEST(SilMetrics, PeaksAreOfMagnitudes) {
  RunMetrics m;
  record_ego_step(m, {0.0, 2.5, 10.0, 0.1, 3.0, 4.0});
  record_ego_step(m, {0.0, 2.5, 10.0, -0.2, 3.0, -7.5});
  record_ego_step(m, {0.0, 2.5, 5.0, 0.3, 3.0, 1.0});
  EXPECT_DOUBLE_EQ(m.peak_lateral_accel_m_s2, 100.0 * std::tan(0.2) / 3.0);
  EXPECT_DOUBLE_EQ(m.peak_jerk_m_s3, 7.5);
}

TEST(SilMetrics, PercentileEdgeCases) {
  EXPECT_EQ(percentile({}, 0.5), 0.0);
  EXPECT_EQ(percentile({3.0}, 0.0), 3.0);
  EXPECT_EQ(percentile({3.0}, 0.99), 3.0);
  const std::vector<double> v = {5, 1, 4, 2, 3};  // unsorted
  EXPECT_EQ(percentile(v, 0.0), 1.0);
  EXPECT_EQ(percentile(v, 0.5), 3.0);
  EXPECT_EQ(percentile(v, 1.0), 5.0);
  EXPECT_EQ(percentile(v, 0.6), 3.0);   // rank 2.4 rounds to 2
  EXPECT_EQ(percentile(v, 0.65), 4.0);  // rank 2.6 rounds to 3
  // Of two, the median is the greater (rank 0.5 rounds up).
  EXPECT_EQ(percentile({1.0, 2.0}, 0.5), 2.0);
  // p99 of 100 values is the 99th smallest, not the greatest.
  std::vector<double> hundred;
  for (int i = 1; i <= 100; ++i) hundred.push_back(double(i));
  EXPECT_EQ(percentile(hundred, 0.99), 99.0);
}

}  // namespace
}  // namespace vigil::sim
