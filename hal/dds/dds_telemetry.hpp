#pragma once
// The telemetry link (architecture.md): publish() copies the frame into a
// lock-free ring and returns, never blocking or allocating; a writer thread
// at normal priority drains the rings into Cyclone DDS, whose dds_write
// allocates. Everything (participant, writers, the thread) is set up by
// start(), before the loop runs. A full ring refuses the newest frame, and
// publish() returns false so the loop counts it in its next status.
#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "hal/dds/spsc_ring.hpp"
#include "hal/telemetry.hpp"

namespace vigil::hal::dds {

class DdsTelemetry final : public TelemetrySink {
 public:
  // Ring sizes in frames: a second of status and events at 100 Hz, a few
  // plans and states (best-effort topics: only the newest matters).
  static constexpr std::size_t kStatusRing = 128, kEventRing = 128, kPlanRing = 4, kStatesRing = 4;
  // How long statuses and events wait for a first subscriber, and after
  // its match for the handshake to settle (ms; see writer_thread()).
  static constexpr int kFirstMatchWaitMs = 500, kMatchSettleMs = 50;

  DdsTelemetry() = default;
  DdsTelemetry(const DdsTelemetry&) = delete;
  DdsTelemetry& operator=(const DdsTelemetry&) = delete;
  ~DdsTelemetry() { stop(); }

  // Before start(): how long statuses and events wait for a first
  // subscriber (tests hold them for as long as they need to look, so that
  // a stalled machine cannot pass the wait before they do).
  void set_first_match_wait_ms(int ms) { first_match_wait_ms_ = ms; }

  // Joins `domain` (DDS_DOMAIN_DEFAULT: the one CYCLONEDDS_URI names). On
  // failure returns false with Cyclone's reason in `error`; the sink stays
  // down (every publish refused, link_up() false) and the loop runs on.
  bool start(std::uint32_t domain, std::string& error);
  // Writes what the rings still hold, waits up to linger_ms for subscribers
  // to acknowledge the reliable samples, stops the thread, leaves the domain.
  void stop(int linger_ms = 2000);

  bool publish(const StatusFrame& f) override { return up() && status_.try_push(f); }
  bool publish(const EventFrame& f) override { return up() && events_.try_push(f); }
  bool publish(const TrajectoryFrame& f) override { return up() && plans_.try_push(f); }
  bool publish(const StatesFrame& f) override { return up() && states_.try_push(f); }
  bool link_up() const override { return up(); }
  std::uint64_t frames_lost() const override { return write_errors(); }

  // Tests: a held writer thread takes nothing, so the rings fill.
  void hold(bool on) { hold_.store(on, std::memory_order_release); }

  // The writer thread's accounts (any thread may read them).
  std::uint64_t status_written() const { return status_written_.load(std::memory_order_acquire); }
  std::uint64_t events_written() const { return events_written_.load(std::memory_order_acquire); }
  std::uint64_t write_errors() const { return write_errors_.load(std::memory_order_acquire); }
  int max_subscribers() const { return max_subscribers_.load(std::memory_order_acquire); }
  std::size_t status_queued() const { return status_.size(); }
  // Every ring empty: the writer thread has taken all the loop published.
  bool drained() const {
    return status_.size() == 0 && events_.size() == 0 && plans_.size() == 0 && states_.size() == 0;
  }

 private:
  bool up() const { return up_.load(std::memory_order_acquire); }
  void writer_thread();
  bool drain_once(bool reliable);
  void note_write(int rc);

  SpscRing<StatusFrame, kStatusRing> status_;
  SpscRing<EventFrame, kEventRing> events_;
  SpscRing<TrajectoryFrame, kPlanRing> plans_;
  SpscRing<StatesFrame, kStatesRing> states_;
  std::atomic<bool> up_{false}, stop_{false}, hold_{false};
  std::atomic<std::uint64_t> status_written_{0}, events_written_{0}, write_errors_{0};
  std::atomic<int> max_subscribers_{0};
  int first_match_wait_ms_ = kFirstMatchWaitMs;  // read by the writer thread it precedes
  std::int32_t participant_ = 0;  // dds_entity_t; 0: none
  std::int32_t writer_[4] = {0, 0, 0, 0};
  std::thread thread_;
};

}  // namespace vigil::hal::dds
