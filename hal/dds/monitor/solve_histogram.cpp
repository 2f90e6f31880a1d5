#include "hal/dds/monitor/solve_histogram.hpp"

#include <algorithm>

namespace vigil::monitor {

namespace {

int highest_bit(std::uint32_t v) {
  int b = 0;
  while (v >>= 1) ++b;
  return b;
}

}  // namespace

std::size_t SolveHistogram::bin_of(std::uint32_t us) {
  if (us < kExactBelowUs) return us;
  const int m = highest_bit(us);  // 7..31
  const int shift = m - 6;        // the top 7 bits pick the bin: 64 per octave
  return kExactBelowUs + kBinsPerOctave * std::size_t(m - 7) +
         (std::size_t(us >> shift) - kBinsPerOctave);
}

double SolveHistogram::bin_low_us(std::size_t bin) {
  if (bin < kExactBelowUs) return double(bin);
  const std::size_t k = bin - kExactBelowUs;
  const int shift = int(k / kBinsPerOctave) + 1;
  return double((std::uint64_t(kBinsPerOctave) + k % kBinsPerOctave) << shift);
}

double SolveHistogram::bin_width_us(std::size_t bin) {
  if (bin < kExactBelowUs) return 1;
  return double(std::uint64_t(1) << ((bin - kExactBelowUs) / kBinsPerOctave + 1));
}

void SolveHistogram::add(std::uint32_t us) {
  ++counts_[bin_of(us)];
  ++count_;
  min_us_ = std::min(min_us_, us);
  max_us_ = std::max(max_us_, us);
}

double SolveHistogram::percentile_us(double p) const {
  if (count_ == 0) return 0;
  if (p <= 0) return min_us_;
  if (p >= 1) return max_us_;
  const std::uint64_t rank = std::uint64_t(p * double(count_ - 1) + 0.5);
  std::uint64_t below = 0;
  for (std::size_t b = 0; b < kBins; ++b) {
    below += counts_[b];
    if (below > rank) {
      // The whole µs in the bin are low .. low + width - 1: their middle.
      const double mid_us = bin_low_us(b) + (bin_width_us(b) - 1) / 2;
      // Every sample is within [min, max]: clamping only brings it closer.
      return std::clamp(mid_us, double(min_us_), double(max_us_));
    }
  }
  return max_us_;  // not reached: the counts add up to count_
}

}  // namespace vigil::monitor
