// vigil-monitor's view and record, fed samples without DDS: what the people
// watching a run read must not be wrong or look live when it is not.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hal/dds/monitor/monitor_state.hpp"
#include "hal/dds/monitor/record.hpp"
#include "hal/dds/monitor/solve_histogram.hpp"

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

// A day of a 10 Hz loop is ~1M solves: the monitor watching it must not
// hold them all. 200k solves spread over 40 µs..60 ms (log-uniform, so
// every octave the histogram has is used) and a few long outliers: the
// percentiles stay within the stated 0.8 %, the max is exact, and the
// memory held for them after 200k solves is what it was after 1k.
TEST(MonitorView, SolvePercentilesStayWithinTheirResolutionInBoundedMemory) {
  MonitorState m;
  const Clock::time_point t0 = Clock::now();
  m.on_status(status(0, 0, 25000), t0);  // INIT's: not among them
  std::vector<double> exact_ms;
  std::uint64_t lcg = 12345;
  std::size_t bytes_after_1k = 0;
  for (std::uint32_t i = 1; i <= 200000; ++i) {
    lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
    const double u = double(lcg >> 11) * 0x1p-53;  // [0, 1)
    std::uint32_t us = std::uint32_t(40.0 * std::pow(1500.0, u));
    if (i % 50000 == 0) us = 180000 + i;  // rare long solves, the last one the max
    exact_ms.push_back(us * 1e-3);
    m.on_status(status(i, i, us), t0);
    if (i == 1000) bytes_after_1k = m.solve_time_bytes();
  }
  ASSERT_EQ(m.solves(), exact_ms.size());
  std::sort(exact_ms.begin(), exact_ms.end());
  // The rank the view has always used: the sample round(p (n - 1)).
  auto exact = [&](double p) {
    return exact_ms[std::size_t(p * double(exact_ms.size() - 1) + 0.5)];
  };
  for (double p : {0.0, 0.01, 0.5, 0.9, 0.99, 0.999}) {
    const double want = exact(p);
    EXPECT_NEAR(m.solve_percentile_ms(p), want, want * 0.008) << "p" << p * 100;
  }
  EXPECT_DOUBLE_EQ(m.solve_percentile_ms(1.0), 380.0);  // exact: 180 ms + 200,000 µs
  EXPECT_DOUBLE_EQ(m.solve_percentile_ms(1.0), exact_ms.back());
  EXPECT_EQ(m.solve_time_bytes(), bytes_after_1k);
  EXPECT_LE(m.solve_time_bytes(), std::size_t(16 * 1024));
  const std::string v = m.snapshot(0, 1, t0);
  EXPECT_TRUE(has(v, "max 380.00 ms  (200000 solves)")) << v;
}

// The histogram's edges: exact below 128 µs, every uint32 µs has a bin (no
// overflow to lose), and within each bin's width the stated bound holds.
TEST(SolveHistogram, IsExactBelow128UsAndBoundedAboveOverTheWholeRange) {
  SolveHistogram h;
  EXPECT_EQ(h.percentile_us(0.5), 0);  // none yet
  for (std::uint32_t us : {0u, 5u, 127u}) h.add(us);
  EXPECT_EQ(h.percentile_us(0.0), 0);
  EXPECT_EQ(h.percentile_us(0.5), 5);
  EXPECT_EQ(h.percentile_us(1.0), 127);
  for (std::uint32_t us : {128u, 255u, 256u, 1183u, 999999u, UINT32_MAX - 1, UINT32_MAX}) {
    SolveHistogram one, two;
    one.add(us);
    EXPECT_EQ(one.percentile_us(0.5), double(us)) << us;  // min = max = the sample
    two.add(us);
    two.add(UINT32_MAX);
    two.add(0);
    EXPECT_NEAR(two.percentile_us(0.5), double(us), us * SolveHistogram::kRelativeError) << us;
  }
  EXPECT_EQ(sizeof(SolveHistogram), sizeof(std::uint64_t) * (SolveHistogram::kBins + 2));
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

// The outcome codes come off the wire: one the monitor does not know is
// named "unknown", in the view, the record and the summary, and counted
// nowhere it could overflow.
TEST(MonitorView, AnOutcomeCodeItDoesNotKnowIsNamedUnknown) {
  MonitorState m;
  auto s = status(0, 1, 1000);
  s.solve_status = 6;  // one past invalid_input
  s.solve_stop = 200;
  m.on_status(s, Clock::now());
  const std::string v = m.snapshot(0, 1, Clock::now());
  EXPECT_TRUE(has(v, "plan        unknown,")) << v;
  const nlohmann::json j = nlohmann::json::parse(record_line(s, 0));
  EXPECT_EQ(j.at("solve_status"), "unknown");
  EXPECT_EQ(j.at("solve_stop"), "unknown");
  EXPECT_TRUE(has(m.summary(), "solves by stop: ")) << m.summary();

  auto known = status(1, 2, 1000);
  known.solve_status = 1;
  known.solve_stop = 4;
  m.on_status(known, Clock::now());
  EXPECT_TRUE(has(m.snapshot(0, 1, Clock::now()), "infeasible (stop: penalty_cap)"));
  EXPECT_TRUE(has(m.summary(), "penalty_cap 1")) << m.summary();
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
