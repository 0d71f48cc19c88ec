#include "srlv/cost/learning.hpp"

#include <cmath>

namespace srlv {
namespace {

// Sum of k^e for k = first..last. Short runs are summed; a long run's tail, from k = 32 on, takes
// the Euler-Maclaurin formula (integral, end corrections and the first derivative term), whose next
// term is below 1e-9 of the sum for the exponents of learning curves (-1 < e <= 0): an evaluation
// must not cost a thousand pow() calls (DESIGN.md: vehicle and cost under 20 us).
double power_sum(long first, long last, double e) {
  constexpr long kDirect = 32;
  double sum = 0;
  long k = first;
  for (; k <= last && (k < kDirect || last - first < 2 * kDirect); ++k) sum += std::pow(static_cast<double>(k), e);
  if (k > last) return sum;
  const double a = static_cast<double>(k), b = static_cast<double>(last);
  const auto f = [e](double x) { return std::pow(x, e); };
  const auto df = [e](double x) { return e * std::pow(x, e - 1.0); };
  const double integral =
      std::abs(e + 1.0) < 1e-12 ? std::log(b / a) : (std::pow(b, e + 1.0) - std::pow(a, e + 1.0)) / (e + 1.0);
  return sum + integral + (f(a) + f(b)) / 2.0 + (df(b) - df(a)) / 12.0;
}

}  // namespace

double wright_unit_factor(double n, double learning_factor) {
  return std::pow(n, std::log(learning_factor) / std::log(2.0));
}

double mean_unit_factor(long first, long last, double learning_factor) {
  const double exponent = std::log(learning_factor) / std::log(2.0);
  return power_sum(first, last, exponent) / static_cast<double>(last - first + 1);
}

}  // namespace srlv
