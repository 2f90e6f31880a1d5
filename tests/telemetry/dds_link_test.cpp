// The DDS sink and a subscriber in one process, over the loopback
// configuration: what is published arrives in order and complete, a late
// subscriber gets the newest status, the first statuses wait (bounded) for a
// subscriber, a domain DDS refuses leaves the link down without stopping
// anything.
#include <gtest/gtest.h>

#include "dds_rig.hpp"
#include "hal/solve_codes.hpp"

namespace vigil::test {
namespace {

hal::StatusFrame status(std::uint32_t seq) {
  hal::StatusFrame f;
  f.seq = seq;
  f.time_us = 100000ull * seq;
  f.mode = hal::Mode::active;
  f.solve_us = 1000 + seq;
  f.solve_stop = hal::StopCode(seq % hal::kStopCodes);
  f.solved = seq % 3 != 0;
  f.counters.cycles = seq + 1;
  return f;
}

TEST(DdsLink, EveryStatusAndEventArrivesInOrder) {
  hal::dds::DdsTelemetry pub;
  hal::dds::TelemetrySubscriber sub;
  std::string error;
  ASSERT_TRUE(sub.start(test_domain(), error)) << error;
  ASSERT_TRUE(pub.start(test_domain(), error)) << error;
  ASSERT_TRUE(wait_matched(pub, sub));
  constexpr std::uint32_t kStatus = 100, kEvents = 20;  // within the rings
  for (std::uint32_t s = 0; s < kStatus; ++s) ASSERT_TRUE(pub.publish(status(s)));
  for (std::uint32_t e = 0; e < kEvents; ++e) {
    hal::EventFrame ev;
    ev.seq = e;
    ev.code = hal::EventCode::input_rejected;
    ev.detail = e % 7;
    ASSERT_TRUE(pub.publish(ev));
  }
  ASSERT_TRUE(pub.publish(hal::TrajectoryFrame{}));
  Received got;
  ASSERT_TRUE(poll_until(
      sub, got, 10, [&] { return got.status.size() >= kStatus && got.events.size() >= kEvents; }))
      << got.status.size() << " status, " << got.events.size() << " events";
  ASSERT_EQ(got.status.size(), kStatus);
  for (std::uint32_t s = 0; s < kStatus; ++s) {
    EXPECT_EQ(got.status[s].seq, s);
    EXPECT_EQ(got.status[s].solve_us, 1000 + s);
    EXPECT_EQ(got.status[s].solve_stop, s % hal::kStopCodes);
    EXPECT_EQ(got.status[s].solved, s % 3 != 0);
    EXPECT_EQ(got.status[s].counters.cycles, s + 1);
    EXPECT_EQ(got.status[s].mode, vigil_telemetry_MODE_ACTIVE);
  }
  ASSERT_EQ(got.events.size(), kEvents);
  for (std::uint32_t e = 0; e < kEvents; ++e) {
    EXPECT_EQ(got.events[e].seq, e);
    EXPECT_EQ(got.events[e].code, vigil_telemetry_EVENT_INPUT_REJECTED);
    EXPECT_EQ(got.events[e].detail, e % 7);
  }
  EXPECT_EQ(pub.status_written(), kStatus);
  EXPECT_EQ(pub.write_errors(), 0u);
}

TEST(DdsLink, LateSubscriberGetsTheNewestStatus) {
  hal::dds::DdsTelemetry pub;
  std::string error;
  ASSERT_TRUE(pub.start(test_domain(), error)) << error;
  constexpr std::uint32_t kStatus = 50;
  for (std::uint32_t s = 0; s < kStatus; ++s) ASSERT_TRUE(pub.publish(status(s)));
  wait_written(pub, kStatus);
  // Only now does anyone subscribe.
  hal::dds::TelemetrySubscriber sub;
  ASSERT_TRUE(sub.start(test_domain(), error)) << error;
  Received got;
  ASSERT_TRUE(poll_until(
      sub, got, 10, [&] { return !got.status.empty() && got.status.back().seq == kStatus - 1; }))
      << "received " << got.status.size();
  // Transient-local: the writer's last `writer_depth` samples, in order
  // (Cyclone keeps only 1 unless the durability service's depth says more).
  const auto depth = std::uint32_t(hal::dds::topic_info(hal::dds::Topic::status).writer_depth);
  ASSERT_EQ(got.status.size(), depth);
  for (std::uint32_t i = 0; i < depth; ++i) EXPECT_EQ(got.status[i].seq, kStatus - depth + i);
  EXPECT_EQ(got.status.back().solve_us, 1000 + kStatus - 1);
}

// A subscriber that is listening before the run starts must get the run's
// first statuses live: they wait in the ring until it is matched. The wait
// is lengthened well past anything this test takes, so that the check holds
// however long the machine stalls the test (with the default 500 ms a
// stalled test could only skip it).
TEST(DdsLink, FirstStatusesWaitForTheFirstSubscriber) {
  hal::dds::DdsTelemetry pub;
  std::string error;
  pub.set_first_match_wait_ms(60000);
  ASSERT_TRUE(pub.start(test_domain(), error)) << error;
  constexpr std::uint32_t kStatus = 5;
  for (std::uint32_t s = 0; s < kStatus; ++s) ASSERT_TRUE(pub.publish(status(s)));
  // Time for a writer thread that did not wait to have written them.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(pub.status_written(), 0u) << "written before anyone subscribed";
  EXPECT_EQ(pub.status_queued(), kStatus);
  hal::dds::TelemetrySubscriber sub;
  ASSERT_TRUE(sub.start(test_domain(), error)) << error;
  Received got;
  ASSERT_TRUE(poll_until(sub, got, 10, [&] { return got.status.size() >= kStatus; }))
      << "received " << got.status.size();
  ASSERT_EQ(got.status.size(), kStatus);
  for (std::uint32_t s = 0; s < kStatus; ++s) EXPECT_EQ(got.status[s].seq, s);
  // The count may trail what was received by one (4 of 5 in a clean CI
  // run of 8fedfeb): wait_written.
  wait_written(pub, kStatus);
  EXPECT_EQ(pub.status_written(), kStatus);
}

// With nobody listening the wait is bounded: the statuses are written anyway.
TEST(DdsLink, WithNobodyListeningStatusesAreWrittenAfterTheWait) {
  hal::dds::DdsTelemetry pub;
  std::string error;
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(pub.start(test_domain(), error)) << error;
  ASSERT_TRUE(pub.publish(status(0)));
  wait_written(pub, 1);
  EXPECT_EQ(pub.status_written(), 1u);
  EXPECT_EQ(pub.max_subscribers(), 0);
  EXPECT_GE(std::chrono::steady_clock::now() - t0,
            std::chrono::milliseconds(hal::dds::DdsTelemetry::kFirstMatchWaitMs));
}

TEST(DdsLink, DomainDdsRefusesLeavesTheLinkDownAndPublishRefuses) {
  hal::dds::DdsTelemetry pub;
  std::string error;
  EXPECT_FALSE(pub.start(300, error));  // beyond the ports of the default mapping
  EXPECT_NE(error.find("cannot join DDS domain"), std::string::npos) << error;
  EXPECT_FALSE(pub.link_up());
  EXPECT_FALSE(pub.publish(status(0)));
  EXPECT_FALSE(pub.publish(hal::EventFrame{}));
}

}  // namespace
}  // namespace vigil::test
