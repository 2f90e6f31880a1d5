// vigil-monitor's view and record, fed samples without DDS: what the people
// watching a run read must not be wrong or look live when it is not.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "hal/dds/monitor/monitor_state.hpp"
#include "hal/dds/monitor/record.hpp"

namespace vigil::monitor {
namespace {

using std::chrono::milliseconds;

vigil_telemetry_PlannerStatus status(std::uint32_t seq, std::uint32_t solves, std::uint32_t us) {
  vigil_telemetry_PlannerStatus s{};
  s.seq = seq;
  s.time_us = 100000ull * seq;  // 10 Hz on the loop clock
  s.mode = vigil_telemetry_MODE_ACTIVE;
  s.solved = true;
  s.solve_us = us;
  s.players = 2;
  s.cost[0] = 1.5;
  s.cost[1] = 2.5;
  s.max_violation = -0.01;
  s.counters.solves = solves;
  s.counters.cycles = seq + 1;
  return s;
}

bool has(const std::string& text, const char* what) { return text.find(what) != std::string::npos; }

TEST(MonitorView, SaysStaleWhenNoStatusHasArrivedForASecond) {
  MonitorState m;
  const Clock::time_point t0 = Clock::now();
  m.on_status(status(0, 1, 1000), t0);
  EXPECT_FALSE(has(m.snapshot(0, 1, t0 + milliseconds(200)), "STALE"));
  const std::string late = m.snapshot(0, 1, t0 + milliseconds(3500));
  EXPECT_TRUE(has(late, "STALE       no status for 3.5 s")) << late;
}

// The loop's own counters leave INIT's start-up solve out (no deadline, on
// its iteration budget): the monitor's max must not be that solve.
TEST(MonitorView, TheStartUpSolveIsNotAmongTheDeadlineBoundSolves) {
  MonitorState m;
  const Clock::time_point t0 = Clock::now();
  m.on_status(status(0, 0, 19312), t0);  // INIT's solve: counters.solves still 0
  m.on_status(status(1, 1, 1183), t0);
  m.on_status(status(2, 2, 1000), t0);
  const std::string v = m.snapshot(0, 1, t0);
  EXPECT_TRUE(has(v, "max 1.18 ms  (2 solves)")) << v;
  EXPECT_TRUE(has(v, "start-up 19.31 ms (no deadline)")) << v;
  EXPECT_TRUE(has(m.summary(), "solves by stop: none 3")) << m.summary();  // every solve counted
}

TEST(MonitorView, ShowsTheFramesLostBehindTheLink) {
  MonitorState m;
  auto s = status(0, 1, 1000);
  s.counters.telemetry_drops = 2;
  s.counters.telemetry_lost = 7;
  m.on_status(s, Clock::now());
  const std::string v = m.snapshot(0, 1, Clock::now());
  EXPECT_TRUE(has(v, "drops 2  lost behind the link 7")) << v;
}

TEST(MonitorView, ANewPublisherRunRestartsTheCycleRate) {
  MonitorState m;
  const Clock::time_point t0 = Clock::now();
  for (std::uint32_t i = 0; i < 20; ++i)
    m.on_status(status(100 + i, i + 1, 1000), t0 + i * milliseconds(100));
  // The publisher is restarted: seq and its loop clock start again.
  for (std::uint32_t i = 0; i < 5; ++i)
    m.on_status(status(i, i + 1, 1000), t0 + (20 + i) * milliseconds(100));
  const std::string v = m.snapshot(0, 1, t0 + 24 * milliseconds(100));
  EXPECT_TRUE(has(v, "cycle rate  10.0 Hz (loop clock)  10.0 Hz received")) << v;
  EXPECT_EQ(m.status_seq().restarts, 1u);
}

TEST(MonitorView, AnInfiniteViolationSaysNoPlan) {
  MonitorState m;
  auto s = status(0, 1, 1000);
  s.max_violation = std::numeric_limits<double>::infinity();
  m.on_status(s, Clock::now());
  const std::string v = m.snapshot(0, 1, Clock::now());
  EXPECT_TRUE(has(v, "no plan returned")) << v;
  EXPECT_FALSE(has(v, "violation inf")) << v;
}

TEST(MonitorRecord, AnInfiniteViolationIsRecordedAsNoPlanWithoutItsCosts) {
  auto s = status(4, 3, 1000);
  s.max_violation = std::numeric_limits<double>::infinity();
  const nlohmann::json j = nlohmann::json::parse(record_line(s, 1.0));
  EXPECT_FALSE(j.at("returned_plan").get<bool>());
  EXPECT_TRUE(j.at("max_violation").is_null());
  EXPECT_TRUE(j.at("cost").is_null());  // the solver's 0s are no plan's cost

  const nlohmann::json ok = nlohmann::json::parse(record_line(status(5, 4, 1000), 1.1));
  EXPECT_TRUE(ok.at("returned_plan").get<bool>());
  EXPECT_DOUBLE_EQ(ok.at("max_violation").get<double>(), -0.01);
  EXPECT_EQ(ok.at("cost"), nlohmann::json({1.5, 2.5}));
}

// Counts in a sample are not trusted as array bounds.
TEST(MonitorRecord, CountsBeyondTheArraysAreClipped) {
  auto s = status(0, 1, 1000);
  s.players = 200;
  EXPECT_EQ(nlohmann::json::parse(record_line(s, 0)).at("cost").size(),
            std::size_t(vigil_telemetry_kMaxAgents));
  vigil_telemetry_PlannedTrajectory p{};
  p.players = 1;
  p.knots = 255;
  const nlohmann::json j = nlohmann::json::parse(record_line(p, 0));
  EXPECT_EQ(j.at("agents").at(0).at("x_m").size(), std::size_t(vigil_telemetry_kPlanKnots));
}

}  // namespace
}  // namespace vigil::monitor
