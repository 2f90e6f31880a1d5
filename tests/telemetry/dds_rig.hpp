#pragma once
// A publisher and a subscriber on the domain of this test executable
// (CYCLONEDDS_URI, set by ctest, is the loopback configuration).
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "hal/dds/dds_telemetry.hpp"
#include "hal/dds/telemetry_subscriber.hpp"
#include "hal/dds/topics.hpp"

namespace vigil::test {

// Given by tests/telemetry/CMakeLists.txt, one per test executable.
inline std::uint32_t test_domain() { return VIGIL_TEST_DDS_DOMAIN; }

// Everything a subscriber received, in arrival order.
struct Received {
  std::vector<vigil_telemetry_PlannerStatus> status;
  std::vector<vigil_telemetry_Event> events;
  int plans = 0, states = 0;
  hal::dds::SampleHandlers handlers() {
    hal::dds::SampleHandlers h;
    h.status = [this](const vigil_telemetry_PlannerStatus& s) { status.push_back(s); };
    h.event = [this](const vigil_telemetry_Event& e) { events.push_back(e); };
    h.plan = [this](const vigil_telemetry_PlannedTrajectory&) { ++plans; };
    h.states = [this](const vigil_telemetry_VehicleState&) { ++states; };
    return h;
  }
};

// Polls until done() or the timeout (s); false on timeout.
template <typename Done>
bool poll_until(hal::dds::TelemetrySubscriber& sub, Received& got, double timeout_s, Done done) {
  const auto h = got.handlers();
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    sub.poll(50, h);
  }
  return true;
}

// Waits until publisher and subscriber have discovered each other.
inline bool wait_matched(const hal::dds::DdsTelemetry& pub,
                         const hal::dds::TelemetrySubscriber& sub, double timeout_s = 10) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (pub.max_subscribers() < 1 || sub.publishers() < 1) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// Waits until the publisher's writer thread has written n statuses; false on
// timeout. It counts a write once dds_write has returned, so a subscriber in
// this process can hold the sample before the count says so.
inline bool wait_written(const hal::dds::DdsTelemetry& pub, std::uint64_t n,
                         double timeout_s = 10) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (pub.status_written() < n) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

}  // namespace vigil::test
