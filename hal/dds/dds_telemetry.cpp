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
    const TopicInfo& info = topic_info(Topic(t));
    const dds_entity_t topic = dds_create_topic(p, info.type, info.name, nullptr, nullptr);
    dds_qos_t* q = writer_qos(Topic(t));
    const dds_entity_t w = topic < 0 ? topic : dds_create_writer(p, topic, q, nullptr);
    dds_delete_qos(q);
    if (w < 0) {
      error = std::string("cannot create the DDS writer of ") + info.name + ": " + dds_strretcode(w);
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

// One pass over the rings; true when anything was written.
bool DdsTelemetry::drain_once() {
  bool wrote = false;
  StatusFrame s;
  while (status_.try_pop(s)) {
    vigil_telemetry_PlannerStatus m{};
    to_message(s, m);
    const int rc = dds_write(writer_[int(Topic::status)], &m);
    note_write(rc);
    if (rc >= 0) status_written_.fetch_add(1, std::memory_order_acq_rel);
    wrote = true;
  }
  EventFrame e;
  while (events_.try_pop(e)) {
    vigil_telemetry_Event m{};
    to_message(e, m);
    const int rc = dds_write(writer_[int(Topic::events)], &m);
    note_write(rc);
    if (rc >= 0) events_written_.fetch_add(1, std::memory_order_acq_rel);
    wrote = true;
  }
  TrajectoryFrame p;
  while (plans_.try_pop(p)) {
    vigil_telemetry_PlannedTrajectory m{};
    to_message(p, m);
    note_write(dds_write(writer_[int(Topic::plans)], &m));
    wrote = true;
  }
  StatesFrame x;
  while (states_.try_pop(x)) {
    vigil_telemetry_VehicleState m{};
    to_message(x, m);
    note_write(dds_write(writer_[int(Topic::states)], &m));
    wrote = true;
  }
  return wrote;
}

void DdsTelemetry::writer_thread() {
  for (;;) {
    const bool stopping = stop_.load(std::memory_order_acquire);
    const bool wrote = !hold_.load(std::memory_order_acquire) && drain_once();
    dds_publication_matched_status_t matched{};
    if (dds_get_publication_matched_status(writer_[int(Topic::status)], &matched) >= 0 &&
        int(matched.current_count) > max_subscribers_.load(std::memory_order_relaxed))
      max_subscribers_.store(int(matched.current_count), std::memory_order_release);
    if (wrote) continue;
    if (stopping) return;
    // Polling keeps the loop's side a plain store: no futex wake, no lock.
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace vigil::hal::dds
