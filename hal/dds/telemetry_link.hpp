#pragma once
// What a host program's --telemetry [--domain N] opens: the DDS link when
// this build has one, else a refusal. The loop never depends on it: when
// DDS cannot start, a message goes to stderr, the sink stays down (the loop
// counts the cycles) and the run goes on.
#include "hal/null_telemetry.hpp"
#include "hal/telemetry.hpp"

namespace vigil::hal::dds {

class TelemetryLink {
 public:
  TelemetryLink() = default;
  TelemetryLink(const TelemetryLink&) = delete;
  TelemetryLink& operator=(const TelemetryLink&) = delete;
  ~TelemetryLink();

  static bool available();  // this build carries the DDS link
  // domain < 0: $VIGIL_DDS_DOMAIN, else CYCLONEDDS_URI's. False (with a
  // message) only when this build has no link or the domain is malformed.
  bool open(const char* program, long domain);
  // The link when opened, else a sink that accepts and forgets.
  TelemetrySink& sink();
  // A lockstep run publishes faster than real time, and on a loaded machine
  // its best-effort rings (4 plans, 4 states) can fill before the writer
  // thread runs: such a run waits here after each cycle, up to max_ms, for
  // the writer to take what it published. A loop in real time never calls it.
  void wait_drained(int max_ms);
  // Flushes the reliable samples to subscribers, leaves the domain and
  // prints the link's accounts beside the loop's.
  void close(const LoopCounters& loop);

 private:
  struct Impl;
  Impl* impl_ = nullptr;  // allocated by open(), before the loop runs
  NullTelemetry none_;
};

}  // namespace vigil::hal::dds
