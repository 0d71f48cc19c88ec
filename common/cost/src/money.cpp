#include "srlv/cost/money.hpp"

#include <fmt/format.h>

#include <string_view>

#include "srlv/core/csv.hpp"
#include "srlv/core/error.hpp"
#include "srlv/data/embedded.hpp"

namespace srlv {
namespace {

constexpr int kModelYear = 2015;

// The embedded tables, parsed once (pricing under the THESIS convention converts in every evaluation).
const CsvTable& table(const char* path) {
  static const CsvTable inflation(data::embedded_file("cost/inflation.csv"), "cost/inflation.csv");
  static const CsvTable rates(data::embedded_file("cost/exchange_rates.csv"), "cost/exchange_rates.csv");
  if (std::string_view(path) == "cost/inflation.csv") return inflation;
  if (std::string_view(path) == "cost/exchange_rates.csv") return rates;
  throw InputError(fmt::format("no money table {}", path));
}

double lookup(const char* path, const char* column, int year) {
  const CsvTable& t = table(path);
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (static_cast<int>(t.number(r, "year")) == year) return t.number(r, column);
  throw InputError(fmt::format("no {} for {} in {}", column, year, path));
}

int year_bound(const char* path, bool last) {
  const CsvTable& t = table(path);
  int y = static_cast<int>(t.number(0, "year"));
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const int v = static_cast<int>(t.number(r, "year"));
    y = last ? std::max(y, v) : std::min(y, v);
  }
  return y;
}

}  // namespace

int MoneyConverter::first_year(const std::string& currency) {
  const int inflation = year_bound("cost/inflation.csv", false);
  return currency == "EUR" ? std::max(inflation, year_bound("cost/exchange_rates.csv", false)) : inflation;
}

int MoneyConverter::last_year(const std::string& currency) {
  const int inflation = year_bound("cost/inflation.csv", true);
  return currency == "EUR" ? std::min(inflation, year_bound("cost/exchange_rates.csv", true)) : inflation;
}

double keur2015_to_output_factor(const std::string& currency, int year) {
  return MoneyConverter(currency, year).from_keur2015(1.0);
}

MoneyConverter::MoneyConverter(std::string currency, int year) : currency_(std::move(currency)), year_(year) {
  if (currency_ != "USD" && currency_ != "EUR")
    throw InputError(fmt::format("currency '{}' is not USD or EUR", currency_));
  if (year_ < first_year(currency_) || year_ > last_year(currency_))
    throw InputError(fmt::format("no exchange or inflation data for {} {} (from {} to {})", currency_, year_,
                                 first_year(currency_), last_year(currency_)));
  const double usd_per_eur_2015 = lookup("cost/exchange_rates.csv", "usd_per_eur", kModelYear);
  const double inflation =
      lookup("cost/inflation.csv", "index_fy2015", year_) / lookup("cost/inflation.csv", "index_fy2015", kModelYear);
  factor_ = usd_per_eur_2015 * inflation;
  if (currency_ == "EUR") factor_ /= lookup("cost/exchange_rates.csv", "usd_per_eur", year_);
}

std::string MoneyConverter::unit() const {
  return fmt::format("k {} ({}{})", currency_, currency_ == "USD" ? "FY" : "", year_);
}

}  // namespace srlv
