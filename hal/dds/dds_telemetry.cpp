#include "hal/dds/dds_telemetry.hpp"

#include <chrono>
#include <cstdio>

#include "hal/dds/messages.hpp"
#include "hal/dds/topics.hpp"

namespace vigil::hal::dds {

bool DdsTelemetry::start(std::uint32_t domain, std::string& error) {
  stop();
  const dds_entity_t p = join_domain(domain, error);
  if (p < 0) return false;
  participant_ = p;
  for (int t = 0; t < kTopics; ++t) {
    const dds_entity_t w = create_writer(p, Topic(t), error);
    if (w < 0) {
      dds_delete(p);
      participant_ = 0;
      return false;
    }
    writer_[t] = w;
  }
  stop_.store(false);
  up_.store(true, std::memory_order_release);
  thread_ = std::thread([this] { writer_thread(); });
  return true;
}

void DdsTelemetry::stop(int linger_ms) {
  if (thread_.joinable()) {
    hold(false);
    stop_.store(true, std::memory_order_release);
    thread_.join();
    // Reliable samples still unacknowledged would be lost with the writer.
    for (Topic t : {Topic::status, Topic::events})
      dds_wait_for_acks(writer_[int(t)], DDS_MSECS(linger_ms));
  }
  up_.store(false, std::memory_order_release);
  if (participant_ > 0) dds_delete(participant_);
  participant_ = 0;
}

void DdsTelemetry::note_write(int rc) {
  if (rc >= 0) return;
  write_errors_.fetch_add(1, std::memory_order_acq_rel);
  // A timeout is a subscriber too slow to acknowledge; anything else means
  // DDS itself no longer works.
  if (rc != DDS_RETCODE_TIMEOUT && up()) {
    up_.store(false, std::memory_order_release);
    std::fprintf(stderr, "vigil telemetry: dds_write failed (%s): the link is down\n",
                 dds_strretcode(rc));
  }
}

namespace {

// Every frame one ring holds, converted to its IDL type and written; true
// when there was any. `written` counts the successful writes (may be null).
template <typename Message, typename Frame, std::size_t N, typename Note>
bool drain(SpscRing<Frame, N>& ring, dds_entity_t writer, std::atomic<std::uint64_t>* written,
           Note&& note_write) {
  bool any = false;
  Frame f;
  while (ring.try_pop(f)) {
    Message m{};
    to_message(f, m);
    const int rc = dds_write(writer, &m);
    note_write(rc);
    if (rc >= 0 && written != nullptr) written->fetch_add(1, std::memory_order_acq_rel);
    any = true;
  }
  return any;
}

}  // namespace

// One pass over the rings; true when anything was written. `reliable`
// false leaves the status and event rings for a later pass.
bool DdsTelemetry::drain_once(bool reliable) {
  const auto note = [this](int rc) { note_write(rc); };
  bool wrote = false;
  if (reliable) {
    wrote |= drain<vigil_telemetry_PlannerStatus>(status_, writer_[int(Topic::status)],
                                                  &status_written_, note);
    wrote |=
        drain<vigil_telemetry_Event>(events_, writer_[int(Topic::events)], &events_written_, note);
  }
  wrote |=
      drain<vigil_telemetry_PlannedTrajectory>(plans_, writer_[int(Topic::plans)], nullptr, note);
  wrote |= drain<vigil_telemetry_VehicleState>(states_, writer_[int(Topic::states)], nullptr, note);
  return wrote;
}

void DdsTelemetry::writer_thread() {
  // Cyclone 0.10 can lose one reliable sample written while a subscriber
  // that is already listening is still being matched (seen as one missing
  // status among the first few, about 1 run in 50 of a SIL run at 14x real
  // time), even after the writer lists it as matched: the reader's side of
  // the handshake (its first heartbeat) may not be done. So statuses and
  // events wait until kMatchSettleMs after the first match, bounded by
  // the first-match wait (kFirstMatchWaitMs) and by the rings filling to half: waiting never drops
  // a frame, and with nobody listening the run only starts its writes later.
  using Clock = std::chrono::steady_clock;
  const Clock::time_point started = Clock::now();
  Clock::time_point matched_at{};
  bool reliable_open = false;
  for (;;) {
    const bool stopping = stop_.load(std::memory_order_acquire);
    dds_publication_matched_status_t matched{};
    const int subscribers =
        dds_get_publication_matched_status(writer_[int(Topic::status)], &matched) >= 0
            ? int(matched.current_count)
            : 0;
    if (subscribers > max_subscribers_.load(std::memory_order_relaxed))
      max_subscribers_.store(subscribers, std::memory_order_release);
    if (!reliable_open) {
      const Clock::time_point now = Clock::now();
      if (subscribers > 0 && matched_at == Clock::time_point{}) matched_at = now;
      const bool settled = matched_at != Clock::time_point{} &&
                           now - matched_at >= std::chrono::milliseconds(kMatchSettleMs);
      reliable_open = settled || stopping || status_.size() >= kStatusRing / 2 ||
                      events_.size() >= kEventRing / 2 ||
                      now - started >= std::chrono::milliseconds(first_match_wait_ms_);
    }
    const bool wrote = !hold_.load(std::memory_order_acquire) && drain_once(reliable_open);
    if (wrote) continue;
    if (stopping) return;
    // Polling keeps the loop's side a plain store: no futex wake, no lock.
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace vigil::hal::dds
