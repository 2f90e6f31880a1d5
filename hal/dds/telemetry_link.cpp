#include "hal/dds/telemetry_link.hpp"

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "hal/dds/dds_telemetry.hpp"
#include "hal/dds/topics.hpp"

namespace vigil::hal::dds {

struct TelemetryLink::Impl {
  DdsTelemetry link;
  const char* program = "";
  std::uint32_t domain = DDS_DOMAIN_DEFAULT;
  std::string failure;  // why DDS did not start; empty when it did
};

TelemetryLink::~TelemetryLink() { delete impl_; }

bool TelemetryLink::available() { return true; }

bool TelemetryLink::open(const char* program, long domain) {
  std::uint32_t d = 0;
  const char* bad = nullptr;
  if (!resolve_domain(domain, d, bad)) {
    std::fprintf(stderr, "%s: %s\n", program, bad);
    return false;
  }
  impl_ = new Impl;
  impl_->program = program;
  impl_->domain = d;
  if (!impl_->link.start(d, impl_->failure)) {
    std::fprintf(stderr, "%s: telemetry link DOWN: %s; running on without it\n", program,
                 impl_->failure.c_str());
  }
  return true;
}

TelemetrySink& TelemetryLink::sink() {
  if (impl_) return impl_->link;
  return none_;
}

void TelemetryLink::wait_drained(int max_ms) {
  if (!impl_) return;
  for (int ms = 0; ms < max_ms && !impl_->link.drained(); ++ms)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void TelemetryLink::close(const LoopCounters& loop) {
  if (!impl_) return;
  Impl& i = *impl_;
  i.link.stop();
  const std::string domain = i.domain == DDS_DOMAIN_DEFAULT ? "default" : std::to_string(i.domain);
  if (!i.failure.empty()) {
    std::fprintf(stderr,
                 "%s: telemetry link was DOWN (%s): %u cycles with the link down, %u frames "
                 "dropped\n",
                 i.program, i.failure.c_str(), loop.telemetry_down_cycles, loop.telemetry_drops);
    return;
  }
  std::fprintf(stderr,
               "%s: telemetry on DDS domain %s: %llu status samples and %llu events written, "
               "%d subscriber(s) at most%s, %llu write errors; the loop dropped %u frames, %u "
               "cycles with the link down\n",
               i.program, domain.c_str(), (unsigned long long)i.link.status_written(),
               (unsigned long long)i.link.events_written(), i.link.max_subscribers(),
               i.link.max_subscribers() == 0 ? " (no subscriber ever matched)" : "",
               (unsigned long long)i.link.write_errors(), loop.telemetry_drops,
               loop.telemetry_down_cycles);
}

}  // namespace vigil::hal::dds
