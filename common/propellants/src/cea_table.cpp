#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "srlv/core/constants.hpp"
#include "srlv/core/csv.hpp"
#include "srlv/core/error.hpp"
#include "srlv/propellants/propellant.hpp"

namespace srlv {
namespace {

std::vector<double> sorted_unique(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), v.end());
  return v;
}

// Index i with axis[i] <= x <= axis[i+1] and the fraction of the way; a single-point axis gives (0, 0).
std::pair<std::size_t, double> bracket(const std::vector<double>& axis, double x) {
  if (axis.size() == 1) return {0, 0.0};
  auto upper = std::upper_bound(axis.begin(), axis.end(), x);
  std::size_t i = upper == axis.begin() ? 0 : static_cast<std::size_t>(upper - axis.begin()) - 1;
  i = std::min(i, axis.size() - 2);
  return {i, (x - axis[i]) / (axis[i + 1] - axis[i])};
}

std::size_t index_of(const std::vector<double>& axis, double x) {
  return static_cast<std::size_t>(std::lower_bound(axis.begin(), axis.end(), x - 1e-9) - axis.begin());
}

ChamberState blend(const ChamberState& a, const ChamberState& b, double t) {
  return {a.temperature_K + t * (b.temperature_K - a.temperature_K), a.gamma + t * (b.gamma - a.gamma),
          a.molar_mass_kg_per_kmol + t * (b.molar_mass_kg_per_kmol - a.molar_mass_kg_per_kmol)};
}

}  // namespace

CeaTable::CeaTable(std::string_view csv_text, std::string name) : name_(std::move(name)) {
  const CsvTable table(csv_text, name_);
  const bool bipropellant = table.has_column("of");
  std::vector<double> pressures, ratios;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    pressures.push_back(bar_to_Pa(table.number(r, "pc_bar")));
    ratios.push_back(bipropellant ? table.number(r, "of") : 0.0);
  }
  pressures_Pa_ = sorted_unique(pressures);
  mixture_ratios_ = sorted_unique(ratios);
  const std::size_t np = pressures_Pa_.size(), nr = mixture_ratios_.size();
  if (table.rows() != np * nr || np < 2)
    throw InputError(
        fmt::format("{}: the rows do not form a full grid of chamber pressure and mixture ratio "
                    "({} rows for {} x {} values)",
                    name_, table.rows(), np, nr));
  grid_.assign(np * nr, ChamberState{});
  std::vector<bool> filled(np * nr, false);
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const auto k = index_of(pressures_Pa_, pressures[r]) * nr + index_of(mixture_ratios_, ratios[r]);
    if (filled[k]) throw InputError(fmt::format("{}: row {} repeats a grid point", name_, r + 1));
    filled[k] = true;
    grid_[k] = {table.number(r, "tc_K"), table.number(r, "gamma"), table.number(r, "m_1n")};
  }
}

ChamberState CeaTable::at(double chamber_pressure_Pa, double mixture_ratio) const {
  if (!chamber_pressure_range_Pa().contains(chamber_pressure_Pa))
    throw InputError(fmt::format("chamber pressure {:.4g} bar is outside the {} data ({:.4g} to {:.4g} bar)",
                                 chamber_pressure_Pa / kPascalPerBar, name_, pressures_Pa_.front() / kPascalPerBar,
                                 pressures_Pa_.back() / kPascalPerBar));
  const std::size_t nr = mixture_ratios_.size();
  if (nr > 1 && !mixture_ratio_range().contains(mixture_ratio))
    throw InputError(fmt::format("mixture ratio {:.4g} is outside the {} data ({:.4g} to {:.4g})", mixture_ratio, name_,
                                 mixture_ratios_.front(), mixture_ratios_.back()));
  const auto [ip, tp] = bracket(pressures_Pa_, chamber_pressure_Pa);
  const auto [ir, tr] = bracket(mixture_ratios_, mixture_ratio);
  const auto& g = grid_;
  const auto low = nr == 1 ? g[ip] : blend(g[ip * nr + ir], g[ip * nr + ir + 1], tr);
  const auto high = nr == 1 ? g[ip + 1] : blend(g[(ip + 1) * nr + ir], g[(ip + 1) * nr + ir + 1], tr);
  return blend(low, high, tp);
}

Range CeaTable::chamber_pressure_range_Pa() const { return {pressures_Pa_.front(), pressures_Pa_.back()}; }

Range CeaTable::mixture_ratio_range() const {
  if (mixture_ratios_.size() == 1) return {0, 0};
  return {mixture_ratios_.front(), mixture_ratios_.back()};
}

}  // namespace srlv
