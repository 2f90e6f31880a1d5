#include "hal/dds/topics.hpp"

#include <cstdlib>

#include "vigil_telemetry.h"

namespace vigil::hal::dds {
namespace {

// Depths: status at 10 Hz (100 Hz in the benchmark) leaves a subscriber
// seconds to take a sample before a newer one replaces it.
const TopicInfo kTopicInfo[kTopics] = {
    {"vigil_planner_status", &vigil_telemetry_PlannerStatus_desc, true, 32, 1024},
    {"vigil_event", &vigil_telemetry_Event_desc, true, 64, 1024},
    {"vigil_planned_trajectory", &vigil_telemetry_PlannedTrajectory_desc, false, 1, 4},
    {"vigil_vehicle_state", &vigil_telemetry_VehicleState_desc, false, 1, 4},
};

// A dds_create_qos() result; the caller deletes it.
dds_qos_t* qos(Topic t, int depth) {
  const TopicInfo& info = kTopicInfo[int(t)];
  dds_qos_t* q = dds_create_qos();
  if (info.reliable) {
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  } else {
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  }
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
  // Cyclone keeps a transient-local writer's history for late joiners by
  // the durability-service history (default depth 1), not by `history`.
  if (info.reliable)
    dds_qset_durability_service(q, 0, DDS_HISTORY_KEEP_LAST, depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  return q;
}

template <typename Create>
dds_entity_t endpoint(dds_entity_t participant, Topic t, bool writer, std::string& error,
                      Create&& create) {
  const TopicInfo& info = kTopicInfo[int(t)];
  const dds_entity_t topic = dds_create_topic(participant, info.type, info.name, nullptr, nullptr);
  dds_qos_t* q = qos(t, writer ? info.writer_depth : info.reader_depth);
  const dds_entity_t e = topic < 0 ? topic : create(participant, topic, q, nullptr);
  dds_delete_qos(q);
  if (e < 0)
    error = std::string("cannot create the DDS ") + (writer ? "writer" : "reader") + " of " +
            info.name + ": " + dds_strretcode(e);
  return e;
}

}  // namespace

const TopicInfo& topic_info(Topic t) { return kTopicInfo[int(t)]; }

dds_entity_t create_writer(dds_entity_t participant, Topic t, std::string& error) {
  return endpoint(participant, t, true, error, dds_create_writer);
}
dds_entity_t create_reader(dds_entity_t participant, Topic t, std::string& error) {
  return endpoint(participant, t, false, error, dds_create_reader);
}

bool resolve_domain(long flag_value, std::uint32_t& domain, const char*& error) {
  error = nullptr;
  long d = flag_value;
  if (d < 0) {
    const char* env = std::getenv("VIGIL_DDS_DOMAIN");
    if (!env || !*env) {
      domain = DDS_DOMAIN_DEFAULT;
      return true;
    }
    char* end = nullptr;
    d = std::strtol(env, &end, 10);
    // Ids DDS cannot use (beyond 232 the default ports overflow) are left
    // for DDS to refuse: the link then reports itself down.
    if (*end != '\0' || d < 0 || d >= long(DDS_DOMAIN_DEFAULT)) {
      error = "VIGIL_DDS_DOMAIN is not a domain id";
      return false;
    }
  }
  domain = std::uint32_t(d);
  return true;
}

dds_entity_t join_domain(std::uint32_t domain, std::string& error) {
  const dds_entity_t p = dds_create_participant(domain, nullptr, nullptr);
  if (p < 0)
    error = std::string("cannot join DDS domain: ") + dds_strretcode(p) +
            " (check CYCLONEDDS_URI and the domain id)";
  return p;
}

}  // namespace vigil::hal::dds
