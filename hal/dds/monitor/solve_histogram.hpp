#pragma once
// Solve times of a run of any length in fixed memory, for the monitor's
// p50/p99/max.
//
// Why a histogram and not the samples: a day of a 10 Hz loop is ~1M solves,
// and keeping them all (sorted again at every refresh) made the monitor's
// memory and refresh time grow for as long as someone watched. Why these
// bins: solve times span 100 µs to seconds, so a fixed relative resolution
// is what the view needs; the log-linear bins of an HDR histogram give it
// over the whole uint32 µs range the status carries, so no value falls
// outside the bins and no overflow bin is needed. Debian ships no C or C++
// HDR histogram, and this is a few lines.
//
// Bins: 1 µs wide below 128 µs (exact: statuses carry whole µs); above,
// each octave [2^m, 2^(m+1)) µs is split into 64 bins of 2^(m-6) µs. A
// percentile is the midpoint of the bin its sample fell in, so it is
// within 2^-7 (0.78 %) of that sample; max and min are kept exactly.
#include <array>
#include <cstddef>
#include <cstdint>

namespace vigil::monitor {

class SolveHistogram {
 public:
  static constexpr std::uint32_t kExactBelowUs = 128;  // 1 µs bins below this
  static constexpr std::size_t kBinsPerOctave = 64;    // above it
  static constexpr std::size_t kOctaves = 32 - 7;      // 2^7 .. 2^32 µs
  static constexpr std::size_t kBins = kExactBelowUs + kBinsPerOctave * kOctaves;
  // Largest |reported - sample| / sample of a percentile.
  static constexpr double kRelativeError = 1.0 / 128;

  void add(std::uint32_t us);
  std::uint64_t count() const { return count_; }
  // The sample of rank round(p (count - 1)) in ascending order, p in [0, 1],
  // to within kRelativeError; p = 0 and 1 are the exact min and max. 0 with
  // no samples.
  double percentile_us(double p) const;

 private:
  static std::size_t bin_of(std::uint32_t us);
  static double bin_low_us(std::size_t bin);
  static double bin_width_us(std::size_t bin);

  std::array<std::uint64_t, kBins> counts_{};
  std::uint64_t count_ = 0;
  std::uint32_t min_us_ = UINT32_MAX, max_us_ = 0;
};

}  // namespace vigil::monitor
