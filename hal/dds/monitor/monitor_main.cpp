// vigil-monitor: subscribes to a Vigil run's telemetry (vigil-sil or
// vigil-firmware-host with --telemetry) and shows it live, records it, or
// prints one snapshot for scripts. Lost samples are reported as gaps.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "hal/dds/monitor/monitor_state.hpp"
#include "hal/dds/monitor/record.hpp"
#include "hal/dds/telemetry_subscriber.hpp"
#include "hal/dds/topics.hpp"

namespace {

std::atomic<bool> g_interrupted{false};

const char* kUsage =
    "usage: vigil-monitor [--domain N] [--once] [--record FILE.jsonl] [--duration S]\n"
    "                     [--until-done] [--wait S] [--no-view] [--refresh-ms MS]\n"
    "  live view of a Vigil run's telemetry over DDS (refreshes in place; Ctrl-C quits)\n"
    "  --once        print one snapshot as soon as a status arrives, then exit (1: none in --wait "
    "s)\n"
    "  --record F    write every sample as a JSON line (topic status|event|plan|states|gap)\n"
    "  --until-done  exit when the publisher that was seen leaves (1: none in --wait s)\n"
    "  --domain N    DDS domain, 0..232 (default: $VIGIL_DDS_DOMAIN, else CYCLONEDDS_URI's)\n"
    "  --duration S  stop after S seconds (default: until interrupted)\n"
    "  --wait S      how long --once and --until-done wait for a first status (default 10)\n"
    "  --no-view     no live view (the default when stdout is not a terminal)\n"
    "  --refresh-ms MS  the live view's period, 10..60000 (default 500)\n"
    "  exit: 0 done, 1 no data, DDS failed or the record could not be written, 2 bad "
    "arguments\n";

struct Options {
  long domain = -1;
  bool once = false, until_done = false, view = true;
  std::string record;
  double duration_s = 0;  // 0: until interrupted
  double wait_s = 10;
  int refresh_ms = 500;
};

// DDS's default port mapping (RTPS: 7400 + 250 × domain + offsets) passes
// port 65535 beyond domain 232, and Cyclone refuses such a participant. A
// monitor without DDS has nothing to do, so an id past 232 is a bad
// argument here (exit 2), not a DDS failure (exit 1); the publishers, which
// run on with the link down, leave it to DDS instead.
constexpr double kMaxDomain = 232;
const char* const kDomainExpected = "a DDS domain id, a whole number in [0, 232]";

bool number(const char* text, double lo, double hi, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0' && out >= lo && out <= hi;
}

bool whole_number(const char* text, double lo, double hi, double& out) {
  return number(text, lo, hi, out) && out == std::floor(out);
}

// Every bad value is named with its flag and what the flag takes, as
// vigil-sil says it (sil_options.cpp), so a script's caller can fix it.
bool parse(int argc, char** argv, Options& o, bool& help, std::string& error) {
  for (int a = 1; a < argc; ++a) {
    const std::string f = argv[a];
    if (f == "--help" || f == "-h") {
      help = true;
      return true;
    } else if (f == "--once") {
      o.once = true;
      continue;
    } else if (f == "--until-done") {
      o.until_done = true;
      continue;
    } else if (f == "--no-view") {
      o.view = false;
      continue;
    }
    const bool has = a + 1 < argc;
    const char* value = has ? argv[a + 1] : "";
    auto need = [&](const char* what) {
      error = has ? "bad value '" + std::string(value) + "' for " + f + ": expected " + what
                  : f + " needs a value (" + what + ")";
      return false;
    };
    double v = 0;
    if (f == "--domain") {
      if (!has || !whole_number(value, 0, kMaxDomain, v)) return need(kDomainExpected);
      o.domain = long(v);
    } else if (f == "--record") {
      if (!has) return need("a file name");
      o.record = value;
    } else if (f == "--duration") {
      if (!has || !number(value, 0.01, 1e7, v)) return need("seconds in [0.01, 10000000]");
      o.duration_s = v;
    } else if (f == "--wait") {
      if (!has || !number(value, 0.01, 1e5, v)) return need("seconds in [0.01, 100000]");
      o.wait_s = v;
    } else if (f == "--refresh-ms") {
      if (!has || !whole_number(value, 10, 60000, v))
        return need("a whole number of milliseconds in [10, 60000]");
      o.refresh_ms = int(v);
    } else {
      error = "unknown argument '" + f + "'";
      return false;
    }
    ++a;
  }
  // The environment's domain is a value like the flag's: the same range.
  const char* env = std::getenv("VIGIL_DDS_DOMAIN");
  if (o.domain < 0 && env && *env) {
    double v = 0;
    if (!whole_number(env, 0, kMaxDomain, v)) {
      error =
          "bad value '" + std::string(env) + "' for VIGIL_DDS_DOMAIN: expected " + kDomainExpected;
      return false;
    }
    o.domain = long(v);
  }
  if (!isatty(STDOUT_FILENO)) o.view = false;  // no escape codes into files and pipes
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using vigil::monitor::Clock;
  Options o;
  bool help = false;
  std::string error;
  if (!parse(argc, argv, o, help, error)) {
    std::fprintf(stderr, "vigil-monitor: %s\n%s", error.c_str(), kUsage);
    return 2;
  }
  if (help) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  std::uint32_t domain = 0;
  const char* bad = nullptr;
  if (!vigil::hal::dds::resolve_domain(o.domain, domain, bad)) {
    std::fprintf(stderr, "vigil-monitor: %s\n", bad);
    return 2;
  }
  std::ofstream record;
  if (!o.record.empty()) {
    record.open(o.record);
    if (!record) {
      std::fprintf(stderr, "vigil-monitor: cannot write %s\n", o.record.c_str());
      return 2;
    }
  }
  vigil::hal::dds::TelemetrySubscriber sub;
  if (!sub.start(domain, error)) {
    std::fprintf(stderr, "vigil-monitor: %s\n", error.c_str());
    return 1;
  }
  std::signal(SIGINT, [](int) { g_interrupted = true; });
  std::signal(SIGTERM, [](int) { g_interrupted = true; });

  const int shown_domain = domain == DDS_DOMAIN_DEFAULT ? -1 : int(domain);
  vigil::monitor::MonitorState state;
  const Clock::time_point start = Clock::now();
  auto since_start = [&](Clock::time_point t) {
    return std::chrono::duration<double>(t - start).count();
  };
  auto write = [&](const std::string& line) {
    if (record.is_open()) record << line << '\n';
  };
  auto gap = [&](const char* topic, std::uint32_t missing, std::uint32_t seq, double rx) {
    if (missing == 0) return;
    write(vigil::monitor::gap_line(topic, missing, seq, rx));
    if (!o.view)
      std::fprintf(stderr, "vigil-monitor: GAP: %u %s samples lost before seq %u\n", missing, topic,
                   seq);
  };
  vigil::hal::dds::SampleHandlers h;
  h.status = [&](const vigil_telemetry_PlannerStatus& s) {
    const Clock::time_point now = Clock::now();
    const double rx = since_start(now);
    gap("status", state.on_status(s, now), s.seq, rx);
    write(vigil::monitor::record_line(s, rx));
  };
  h.event = [&](const vigil_telemetry_Event& e) {
    const double rx = since_start(Clock::now());
    gap("event", state.on_event(e), e.seq, rx);
    write(vigil::monitor::record_line(e, rx));
  };
  h.plan = [&](const vigil_telemetry_PlannedTrajectory& p) {
    state.on_plan(p);
    write(vigil::monitor::record_line(p, since_start(Clock::now())));
  };
  h.states = [&](const vigil_telemetry_VehicleState& v) {
    state.on_states(v);
    write(vigil::monitor::record_line(v, since_start(Clock::now())));
  };

  bool seen_publisher = false;
  int exit_code = 0;
  Clock::time_point last_view{}, first_status{};
  // A record that cannot be written (disk full) is a failed run for the
  // script that asked for it, not a silently short file.
  const auto record_failed = [&] {
    if (!record.is_open() || record.good()) return false;
    std::fprintf(stderr, "vigil-monitor: writing %s failed: the record is incomplete\n",
                 o.record.c_str());
    return true;
  };
  while (!g_interrupted) {
    const int n = sub.poll(50, h);
    if (n < 0) {
      std::fprintf(stderr, "vigil-monitor: DDS read failed: %s\n", dds_strretcode(n));
      exit_code = 1;
      break;
    }
    if (record_failed()) {
      exit_code = 1;
      break;
    }
    const Clock::time_point now = Clock::now();
    const double t = since_start(now);
    // --once: a moment for the other topics' history to arrive too.
    if (o.once && state.has_status() && first_status == Clock::time_point{}) first_status = now;
    if (o.once && state.has_status() && now - first_status >= std::chrono::milliseconds(300)) {
      std::fputs(state.snapshot(shown_domain, sub.publishers(), now).c_str(), stdout);
      break;
    }
    const int publishers = sub.publishers();
    seen_publisher = seen_publisher || publishers > 0 || state.has_status();
    // Done: the publisher left and nothing more is arriving.
    if (o.until_done && seen_publisher && publishers == 0 && n == 0) break;
    if (t > o.wait_s && ((o.once && !state.has_status()) || (o.until_done && !seen_publisher))) {
      std::fprintf(stderr, "vigil-monitor: no %s on domain %s within %.1f s\n",
                   o.once ? "status sample" : "publisher",
                   shown_domain < 0 ? "default" : std::to_string(shown_domain).c_str(), o.wait_s);
      exit_code = 1;
      break;
    }
    if (o.duration_s > 0 && t >= o.duration_s) break;
    if (o.view && now - last_view >= std::chrono::milliseconds(o.refresh_ms)) {
      last_view = now;
      std::fputs("\033[H\033[2J", stdout);  // home, clear: refresh in place
      std::fputs(state.snapshot(shown_domain, publishers, now).c_str(), stdout);
      std::fflush(stdout);
    }
  }
  if (o.once && !state.has_status()) exit_code = 1;
  if (record.is_open()) {
    record.flush();
    if (exit_code == 0 && record_failed()) exit_code = 1;
  }
  std::printf("%s\n", state.summary().c_str());
  return exit_code;
}
