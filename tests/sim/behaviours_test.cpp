// The SIL agents' controllers on their own, without a world.
#include "sim_mujoco/sil/behaviours.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace vigil::sim {
namespace {

// A car driving north along x = 0 at 8 m/s, the ego somewhere on its road.
double yielding_speed(double ego_y) {
  planner::Polyline<double> lane;
  lane.points[0] = {0.0, -1000.0};
  lane.points[1] = {0.0, 1000.0};
  lane.count = 2;
  const AgentController c(Behaviour::yielding, lane, 8.0, Lapse{}, nullptr);
  const AgentView self{0.0, 0.0, 0.0, 8.0, 0.0, true};
  return c.targets(1.0, self, 0.0, ego_y).speed_m_s;
}

TEST(Behaviours, YieldingSlowsForTheEgoAheadAndStopsShortOfIt) {
  EXPECT_DOUBLE_EQ(yielding_speed(40.0), 8.0);  // far ahead
  EXPECT_DOUBLE_EQ(yielding_speed(kYieldFromM), 8.0);
  EXPECT_NEAR(yielding_speed(21.0), 8.0 * (21.0 - kYieldStopM) / (kYieldFromM - kYieldStopM),
              1e-12);
  EXPECT_DOUBLE_EQ(yielding_speed(kYieldStopM), 0.0);
  EXPECT_DOUBLE_EQ(yielding_speed(5.0), 0.0);
  EXPECT_DOUBLE_EQ(yielding_speed(-5.0), 8.0);  // behind it: nothing to give way to
}

TEST(Behaviours, YieldingIsAName) {
  Behaviour b;
  ASSERT_TRUE(parse_behaviour("yielding", b));
  EXPECT_EQ(b, Behaviour::yielding);
  EXPECT_STREQ(to_string(b), "yielding");
}

// load_replay on `text` written to a file of its own; the samples read
// into `out`, the message (empty on success) returned. Messages start with
// the path, so tests compare what follows it.
std::string replay_error(const std::string& name, const std::string& text,
                         std::vector<ReplaySample>& out) {
  const std::string path = ::testing::TempDir() + "vigil-replay-" + name + ".csv";
  std::ofstream(path, std::ios::binary) << text;
  std::string error;
  const bool ok = load_replay(path, out, error);
  EXPECT_EQ(ok, error.empty()) << error;
  if (error.compare(0, path.size(), path) == 0) error.erase(0, path.size());
  return error;
}
std::string replay_error(const std::string& name, const std::string& text) {
  std::vector<ReplaySample> out;
  return replay_error(name, text, out);
}

TEST(Replay, ReadsSamplesWithOrWithoutAHeader) {
  std::vector<ReplaySample> r;
  ASSERT_EQ(replay_error("header", "t,x,y,v\n0,-1.5,15,3.1\n0.5,-1.5,13.5,3\n", r), "");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[1].t_s, 0.5);
  EXPECT_EQ(r[1].x_m, -1.5);
  EXPECT_EQ(r[1].y_m, 13.5);
  EXPECT_EQ(r[1].v_m_s, 3.0);
  // No header; Windows line ends, spaces after commas and a blank last line.
  ASSERT_EQ(replay_error("plain", "0, -1.5, 15, 3.1\r\n1, -1.5, 12, 3\r\n\r\n", r), "");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[1].y_m, 12.0);
  EXPECT_EQ(r[1].v_m_s, 3.0);
}

// A first line is a header only when none of its fields is a number: one
// that starts with '.' or '+' is data like any other.
TEST(Replay, AFirstLineOfNumbersIsData) {
  std::vector<ReplaySample> r;
  ASSERT_EQ(replay_error("dot", ".5,-1.5,15,3\n1,-1.5,12,3\n", r), "");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].t_s, 0.5);
  ASSERT_EQ(replay_error("plus", "+0,+1.5,15,3\n1,-1.5,12,3\n", r), "");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].x_m, 1.5);
  // A header that is half numbers is a bad data line, not a header.
  EXPECT_EQ(replay_error("half", "t,0,y,v\n0,-1.5,15,3\n1,-1.5,12,3\n"),
            ":1: field 1 (t, s) is not a finite number: \"t\"");
}

TEST(Replay, EveryLineHasExactlyFourNumbers) {
  EXPECT_EQ(replay_error("five", "t,x,y,v\n0,-1.5,15,3,7\n1,-1.5,12,3\n"),
            ":2: expected 4 comma-separated fields t,x,y,v (s, m, m, m/s), got 5");
  EXPECT_EQ(replay_error("three", "0,-1.5,15,3\n1,-1.5,12\n"),
            ":2: expected 4 comma-separated fields t,x,y,v (s, m, m, m/s), got 3");
  EXPECT_EQ(replay_error("junk", "0,-1.5,15,3\n1,-1.5,12,3abc\n"),
            ":2: field 4 (v, m/s) is not a finite number: \"3abc\"");
  EXPECT_EQ(replay_error("empty-field", "0,-1.5,,15,3\n"),
            ":1: expected 4 comma-separated fields t,x,y,v (s, m, m, m/s), got 5");
  EXPECT_EQ(replay_error("blank-field", "0,-1.5, ,3\n1,-1.5,12,3\n"),
            ":1: field 3 (y, m) is not a finite number: \" \"");
  EXPECT_EQ(replay_error("nan", "0,-1.5,15,3\n1,nan,12,3\n"),
            ":2: field 2 (x, m) is not a finite number: \"nan\"");
}

TEST(Replay, TimeMustIncreaseAndTwoSamplesAreNeeded) {
  EXPECT_EQ(replay_error("time", "0,-1.5,15,3\n0,-1.5,12,3\n"), ":2: time must increase");
  EXPECT_EQ(replay_error("one", "t,x,y,v\n0,-1.5,15,3\n"), ": a replay needs at least two samples");
}

}  // namespace
}  // namespace vigil::sim
