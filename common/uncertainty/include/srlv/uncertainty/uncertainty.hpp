#pragma once
// Uncertainty analysis of a fixed design (issue 12; the thesis's chapter 8): the one-at-a-time
// cases of a set of uncertain parameters, their Monte Carlo samples and the statistics of the
// results. Pure functions over small value types: no config, no model, no files, no threads. The
// commands (`srlv sensitivity`, `srlv montecarlo`) set the values into configs and evaluate them.
//
// Determinism: sample i's draws depend only on the seed and i (its own generator, seeded by
// splitmix64 of both; the conversions from bits to numbers are ours, not the standard library's,
// whose distributions differ between implementations), so a Monte Carlo's samples and statistics
// are the same whatever evaluates them, in whatever order.

#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <vector>

namespace srlv::uncertainty {

enum class Distribution {
  uniform,     // over [low, high]
  normal,      // mean the middle of [low, high], standard deviation a quarter of its width
  triangular,  // over [low, high], its mode the nominal value
};

// One uncertain parameter, its range resolved against its nominal value.
struct UncertainParameter {
  std::string path;        // the config field, e.g. "cost.transcost.fc"
  double nominal = 0;      // the design's value (or the model's default)
  double change = 0;       // as given: > 0, a fraction of nominal when relative
  double change_down = 0;  // as given, the minus side's (= change unless set)
  bool relative = false;
  bool one_sided = false;  // only + change: the range [nominal, high]
  Distribution distribution = Distribution::uniform;

  double high() const { return nominal + (relative ? change * nominal : change); }
  double low() const { return one_sided ? nominal : nominal - (relative ? change_down * nominal : change_down); }
};

// One one-at-a-time case: parameter `parameter` at `value`, everything else nominal.
struct OneAtATimeCase {
  std::size_t parameter = 0;  // index into the parameters
  double change = 0;          // signed, as given (a fraction when relative)
  double value = 0;
};

// + and - of each parameter in order (only + for a one-sided one).
std::vector<OneAtATimeCase> one_at_a_time(std::span<const UncertainParameter> parameters);

// 100 (x / x0 - 1); NaN when x0 is 0.
double change_pct(double x, double x0);

// The generator of one sample: mt19937_64 seeded with splitmix64(seed, index).
class SampleStream {
 public:
  SampleStream(std::uint64_t seed, std::uint64_t index);
  double uniform();          // in [0, 1), 53 random bits
  double open_uniform();     // in (0, 1)
  double standard_normal();  // Box-Muller, one of the pair
 private:
  std::mt19937_64 engine_;
};

std::uint64_t splitmix64(std::uint64_t x);

// A draw of one parameter (its distribution over its range) from the stream.
double draw(const UncertainParameter& parameter, SampleStream& stream);

// The values of every parameter for sample `index`, then `extra_normals` standard normal draws (the
// CERs' log errors when they are sampled), all from the sample's own stream.
struct SampleDraw {
  std::vector<double> values;   // per parameter
  std::vector<double> normals;  // extra standard normals
};
SampleDraw draw_sample(std::span<const UncertainParameter> parameters, std::size_t extra_normals, std::uint64_t seed,
                       std::uint64_t index);

// Statistics of a set of results: mean, sample standard deviation (n - 1), and the 5th, 50th and
// 95th percentiles (linear between order statistics, Hyndman and Fan's type 7, as R and NumPy's
// default). Empty input: all NaN.
struct Summary {
  double mean = 0, sd = 0, p5 = 0, p50 = 0, p95 = 0;
  std::size_t count = 0;
};
Summary summarize(std::span<const double> values);
double percentile(std::span<const double> sorted, double q);  // q in [0, 1], `sorted` ascending

// The mean of the first k values for k = 1 .. n (the convergence plot).
std::vector<double> running_mean(std::span<const double> values);

// A histogram of `bins` equal bins over [min, max] of the values (counts), for the plot.
struct Histogram {
  double min = 0, max = 0, width = 0;
  std::vector<std::size_t> counts;
};
Histogram histogram(std::span<const double> values, std::size_t bins);

}  // namespace srlv::uncertainty
