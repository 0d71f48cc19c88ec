#pragma once
// Validation error statistics of thesis Eq. 3.35-3.37 (after van Kesteren).

#include <span>

namespace srlv {

struct ErrorStatistics {
  double mean_relative_error_pct = 0;  // mu, Eq. 3.35
  double mean_absolute_error_pct = 0;  // E, Eq. 3.36
  double standard_deviation_pct = 0;   // sigma, Eq. 3.37
  int samples = 0;
};

// Relative errors are (model - actual) / actual, the sign of the thesis's tables (Eq. 3.35 as printed
// has the opposite sign; Table 3.6 shows the ideal thrust, which is above the real engines', with a
// positive mu). sigma is the population standard deviation of the relative errors about mu, dividing
// by n: that is what reproduces Tables 3.5, 3.6, 3.9 and 3.11 from their own data (Eq. 3.37 prints
// n - 1, which gives values 4-6 % larger than the tables).
ErrorStatistics error_statistics(std::span<const double> actual, std::span<const double> model);

}  // namespace srlv
