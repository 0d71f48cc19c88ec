#include "srlv/uncertainty/uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace srlv::uncertainty {

std::vector<OneAtATimeCase> one_at_a_time(std::span<const UncertainParameter> parameters) {
  std::vector<OneAtATimeCase> out;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const auto& p = parameters[i];
    out.push_back({i, p.change, p.high()});
    if (!p.one_sided) out.push_back({i, -p.change_down, p.low()});
  }
  return out;
}

double change_pct(double x, double x0) {
  return x0 == 0 ? std::numeric_limits<double>::quiet_NaN() : 100.0 * (x / x0 - 1.0);
}

// Steele, Lea and Flood, "Fast splittable pseudorandom number generators" (2014): the finaliser
// of SplitMix64, a bijection that spreads nearby inputs over the whole range.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

SampleStream::SampleStream(std::uint64_t seed, std::uint64_t index) : engine_(splitmix64(splitmix64(seed) ^ index)) {}

double SampleStream::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double SampleStream::open_uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53; }

double SampleStream::standard_normal() {
  const double u1 = open_uniform(), u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double draw(const UncertainParameter& p, SampleStream& s) {
  const double lo = p.low(), hi = p.high();
  switch (p.distribution) {
    case Distribution::uniform: return lo + (hi - lo) * s.uniform();
    case Distribution::normal: return 0.5 * (lo + hi) + 0.25 * (hi - lo) * s.standard_normal();
    case Distribution::triangular: {
      // Inverse CDF of the triangular distribution (lo, mode, hi).
      const double mode = std::clamp(p.nominal, lo, hi), u = s.uniform();
      if (!(hi > lo)) return lo;
      const double split = (mode - lo) / (hi - lo);
      return u < split ? lo + std::sqrt(u * (hi - lo) * (mode - lo))
                       : hi - std::sqrt((1.0 - u) * (hi - lo) * (hi - mode));
    }
  }
  return p.nominal;
}

SampleDraw draw_sample(std::span<const UncertainParameter> parameters, std::size_t extra_normals, std::uint64_t seed,
                       std::uint64_t index) {
  SampleStream s(seed, index);
  SampleDraw out;
  out.values.reserve(parameters.size());
  for (const auto& p : parameters) out.values.push_back(draw(p, s));
  out.normals.reserve(extra_normals);
  for (std::size_t k = 0; k < extra_normals; ++k) out.normals.push_back(s.standard_normal());
  return out;
}

double percentile(std::span<const double> sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(h));
  if (k + 1 >= sorted.size()) return sorted.back();
  return sorted[k] + (h - static_cast<double>(k)) * (sorted[k + 1] - sorted[k]);
}

Summary summarize(std::span<const double> values) {
  Summary s;
  s.count = values.size();
  if (values.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan, nan, nan, 0};
  }
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double squares = 0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sd = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0.0;
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  s.p5 = percentile(sorted, 0.05);
  s.p50 = percentile(sorted, 0.50);
  s.p95 = percentile(sorted, 0.95);
  return s;
}

std::vector<double> running_mean(std::span<const double> values) {
  std::vector<double> out;
  out.reserve(values.size());
  double sum = 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    sum += values[k];
    out.push_back(sum / static_cast<double>(k + 1));
  }
  return out;
}

Histogram histogram(std::span<const double> values, std::size_t bins) {
  Histogram h;
  h.counts.assign(std::max<std::size_t>(bins, 1), 0);
  if (values.empty()) return h;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  h.min = *lo;
  h.max = *hi;
  h.width = (h.max - h.min) / static_cast<double>(h.counts.size());
  for (double v : values) {
    std::size_t k = h.width > 0 ? static_cast<std::size_t>((v - h.min) / h.width) : 0;
    h.counts[std::min(k, h.counts.size() - 1)] += 1;
  }
  return h;
}

}  // namespace srlv::uncertainty
