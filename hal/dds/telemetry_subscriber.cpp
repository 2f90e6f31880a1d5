#include "hal/dds/telemetry_subscriber.hpp"

#include "hal/dds/topics.hpp"

namespace vigil::hal::dds {
namespace {

// Takes in batches into a reused buffer: the types are fixed-size, so
// Cyclone copies into them without allocating per sample.
template <typename Msg, typename Handler>
int take_all(dds_entity_t reader, const Handler& handle) {
  constexpr int kBatch = 32;
  static thread_local Msg buffer[kBatch];
  void* samples[kBatch];
  dds_sample_info_t info[kBatch];
  for (int i = 0; i < kBatch; ++i) samples[i] = &buffer[i];
  int taken = 0;
  for (;;) {
    const dds_return_t n = dds_take(reader, samples, info, kBatch, kBatch);
    if (n < 0) return n;
    for (int i = 0; i < n; ++i)
      if (info[i].valid_data) {
        ++taken;
        if (handle) handle(buffer[i]);
      }
    if (n < kBatch) return taken;
  }
}

}  // namespace

TelemetrySubscriber::~TelemetrySubscriber() {
  if (participant_ > 0) dds_delete(participant_);
}

bool TelemetrySubscriber::start(std::uint32_t domain, std::string& error) {
  const dds_entity_t p = join_domain(domain, error);
  if (p < 0) return false;
  participant_ = p;
  waitset_ = dds_create_waitset(p);
  for (int t = 0; t < kTopics; ++t) {
    const dds_entity_t r = create_reader(p, Topic(t), error);
    const dds_entity_t cond = r < 0 ? r : dds_create_readcondition(r, DDS_ANY_STATE);
    const dds_return_t attached = cond < 0 ? cond : dds_waitset_attach(waitset_, cond, r);
    if (attached < 0) {
      if (r >= 0)
        error = std::string("cannot wait on the DDS reader of ") + topic_info(Topic(t)).name +
                ": " + dds_strretcode(attached);
      dds_delete(p);
      participant_ = 0;
      return false;
    }
    reader_[t] = r;
  }
  return true;
}

int TelemetrySubscriber::poll(int timeout_ms, const SampleHandlers& h) {
  const dds_return_t w = dds_waitset_wait(waitset_, nullptr, 0, DDS_MSECS(timeout_ms));
  if (w < 0) return w;
  int total = 0;
  const int counts[kTopics] = {
      take_all<vigil_telemetry_PlannerStatus>(reader_[int(Topic::status)], h.status),
      take_all<vigil_telemetry_Event>(reader_[int(Topic::events)], h.event),
      take_all<vigil_telemetry_PlannedTrajectory>(reader_[int(Topic::plans)], h.plan),
      take_all<vigil_telemetry_VehicleState>(reader_[int(Topic::states)], h.states)};
  for (int c : counts) {
    if (c < 0) return c;
    total += c;
  }
  return total;
}

int TelemetrySubscriber::publishers() const {
  dds_subscription_matched_status_t st{};
  if (dds_get_subscription_matched_status(reader_[int(Topic::status)], &st) < 0) return 0;
  return int(st.current_count);
}

}  // namespace vigil::hal::dds
