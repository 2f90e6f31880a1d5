#pragma once
// Keeps every status frame and event of a SIL run in storage reserved up
// front (the loop thread never allocates); beyond it, frames are refused
// and the loop counts the drops.
#include <cstddef>
#include <vector>

#include "hal/telemetry.hpp"

namespace vigil::sim {

class RecordingTelemetry final : public hal::TelemetrySink {
 public:
  RecordingTelemetry(std::size_t max_status, std::size_t max_events) {
    status_.reserve(max_status);
    events_.reserve(max_events);
  }
  bool publish(const hal::StatusFrame& f) override {
    if (status_.size() == status_.capacity()) return false;
    status_.push_back(f);
    return true;
  }
  bool publish(const hal::EventFrame& e) override {
    if (events_.size() == events_.capacity()) return false;
    events_.push_back(e);
    return true;
  }
  const std::vector<hal::StatusFrame>& status() const { return status_; }
  const std::vector<hal::EventFrame>& events() const { return events_; }

 private:
  std::vector<hal::StatusFrame> status_;
  std::vector<hal::EventFrame> events_;
};

}  // namespace vigil::sim
