#pragma once
// Money in the currency and year the user chooses. The cost model works in k EUR of 2015 (its CERs
// and work-year cost, thesis section 5.2); a result is converted at the edge: to US dollars of 2015
// at the 2015 exchange rate (Appendix D), then to the fiscal year with the NASA inflation index
// (Appendix E, extended with the NASA New Start Inflation Index), and, for euros of another year,
// back at that year's exchange rate. data/cost/ holds both tables with their sources.

#include <string>

namespace srlv {

class MoneyConverter {
 public:
  // Throws InputError for a currency other than "USD" or "EUR" or a year outside the tables.
  MoneyConverter(std::string currency, int year);

  double from_keur2015(double keur2015) const { return keur2015 * factor_; }
  const std::string& currency() const { return currency_; }
  int year() const { return year_; }
  std::string unit() const;  // e.g. "k USD (FY2018)"

  static int first_year(const std::string& currency);
  static int last_year(const std::string& currency);

 private:
  std::string currency_;
  int year_;
  double factor_;
};

// MoneyConverter(currency, year).from_keur2015(1), from tables parsed once (cheap to call).
double keur2015_to_output_factor(const std::string& currency, int year);

}  // namespace srlv
