#pragma once
// Topic names and QoS, shared by the publishing link and its subscribers
// so both sides always agree (README, "Telemetry").
//   status, events: reliable, transient-local, keep-last (bounded): a late
//                   subscriber gets the newest samples, none is lost to a
//                   subscriber that keeps up.
//   plans, states:  best-effort, volatile, keep-last 1: only the newest
//                   matters, and losing one costs nothing.
#include <cstdint>
#include <string>

#include "dds/dds.h"

namespace vigil::hal::dds {

enum class Topic : std::uint8_t { status, events, plans, states };
inline constexpr int kTopics = 4;

struct TopicInfo {
  const char* name;
  const dds_topic_descriptor_t* type;
  bool reliable;
  int writer_depth;  // samples kept by the writer (transient-local: for late joiners)
  int reader_depth;  // samples a subscriber buffers before it must take them
};

const TopicInfo& topic_info(Topic t);

// The topic on `participant` and a writer or reader of it with the QoS
// above, or < 0 with the reason in error (the link and its subscribers
// create their endpoints the same way).
dds_entity_t create_writer(dds_entity_t participant, Topic t, std::string& error);
dds_entity_t create_reader(dds_entity_t participant, Topic t, std::string& error);

// A participant on the domain, or < 0 with the reason in error (both the
// link and its subscribers say the same thing when DDS cannot start).
dds_entity_t join_domain(std::uint32_t domain, std::string& error);

// Domain to join: the flag's value when given (>= 0), else $VIGIL_DDS_DOMAIN,
// else the one CYCLONEDDS_URI's configuration names (DDS_DOMAIN_DEFAULT, 0
// without a configuration). False with a message for a bad value.
bool resolve_domain(long flag_value, std::uint32_t& domain, const char*& error);

}  // namespace vigil::hal::dds
