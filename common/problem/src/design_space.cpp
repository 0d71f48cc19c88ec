#include "srlv/problem/design_space.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "srlv/core/constants.hpp"
#include "srlv/core/error.hpp"

namespace srlv::problem {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

const config::Parameter* parameter_at(const Message& m, const FieldDescriptor* f, int index) {
  const Reflection* r = m.GetReflection();
  return static_cast<const config::Parameter*>(index >= 0 ? &r->GetRepeatedMessage(m, f, index) : &r->GetMessage(m, f));
}

config::Parameter* mutable_parameter_at(Message& m, const FieldDescriptor* f, int index) {
  const Reflection* r = m.GetReflection();
  return static_cast<config::Parameter*>(index >= 0 ? r->MutableRepeatedMessage(&m, f, index)
                                                    : r->MutableMessage(&m, f));
}

}  // namespace

DesignSpace::DesignSpace(const config::Document& doc, Scope scope, std::vector<std::string> solved) {
  const auto& cfg = doc.config();
  const auto scan = [&](const Message& m, int stage, config::FieldPath where) {
    const Descriptor* d = m.GetDescriptor();
    const Reflection* r = m.GetReflection();
    for (int i = 0; i < d->field_count(); ++i) {
      const FieldDescriptor* f = d->field(i);
      if (f->message_type() != config::Parameter::descriptor()) continue;
      if (std::find(solved.begin(), solved.end(), f->name()) != solved.end()) continue;
      const int count = f->is_repeated() ? r->FieldSize(m, f) : (r->HasField(m, f) ? 1 : 0);
      for (int k = 0; k < count; ++k) {
        const int index = f->is_repeated() ? k : -1;
        const auto* p = parameter_at(m, f, index);
        if (!p->has_min() && !p->has_max()) continue;
        auto path = where;
        path.push_back({f->name(), index});
        if (!p->has_min() || !p->has_max()) doc.fail(path, "a free parameter needs both min and max");
        // Every design parameter is a physical size, angle, time, pressure or ratio: bounds beyond a
        // billion of their units are typing errors (and overflow the search's arithmetic).
        constexpr double kLargestBound = 1e9;
        if (!(std::abs(p->min()) <= kLargestBound && std::abs(p->max()) <= kLargestBound))
          doc.fail(path, fmt::format("min {} and max {} must be finite and within +-1e9", p->min(), p->max()));
        if (!(p->min() <= p->max())) doc.fail(path, fmt::format("min {} is above max {}", p->min(), p->max()));
        if (p->has_value()) doc.fail(path, "is both fixed (value) and free (min/max)");
        entries_.push_back({stage, f->number(), index, variable_of(f->name())});
        names_.push_back(config::to_string(path));
        bounds_.lower.push_back(p->min());
        bounds_.upper.push_back(p->max());
      }
    }
  };
  if (scope != Scope::return_trajectory)
    for (int s = 0; s < cfg.stage_size(); ++s) scan(cfg.stage(s), s, {{"stage", s}});
  if (scope != Scope::vehicle_and_ascent && cfg.has_reuse()) scan(cfg.reuse(), -1, {{"reuse"}});
}

config::Config DesignSpace::fill(const config::Config& base, std::span<const double> x) const {
  if (x.size() != entries_.size())
    throw std::invalid_argument(
        fmt::format("a design vector of {} values for {} free parameters", x.size(), entries_.size()));
  config::Config out = base;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const auto& e = entries_[i];
    Message& m =
        e.stage >= 0 ? static_cast<Message&>(*out.mutable_stage(e.stage)) : static_cast<Message&>(*out.mutable_reuse());
    auto* p = mutable_parameter_at(m, m.GetDescriptor()->FindFieldByNumber(e.field), e.index);
    p->Clear();
    p->set_value(x[i]);
  }
  return out;
}

DesignSpace::Variable DesignSpace::variable_of(std::string_view field) {
  using V = Variable;
  static constexpr std::array<std::pair<std::string_view, V>, 16> kFields = {{
      {"chamber_pressure_bar", V::chamber_pressure},
      {"exit_pressure_bar", V::exit_pressure},
      {"stage_diameter_m", V::stage_diameter},
      {"exit_diameter_m", V::exit_diameter},
      {"burn_time_s", V::burn_time},
      {"coast_time_s", V::coast_time},
      {"mixture_ratio", V::mixture_ratio},
      {"pitch_deg", V::pitch},
      {"boostback_time_s", V::boostback_time},
      {"boostback_pitch_deg", V::boostback_pitch},
      {"yaw_deg", V::yaw},
      {"reentry_start_altitude_m", V::reentry_start_altitude},
      {"reentry_end_altitude_m", V::reentry_end_altitude},
      {"landing_burn_start_altitude_m", V::landing_burn_start_altitude},
      {"landing_downrange_m", V::landing_downrange},
      {"velocity_reduction_time_s", V::velocity_reduction_time},
  }};
  for (const auto& [name, variable] : kFields)
    if (name == field) return variable;
  throw InputError(fmt::format("the design parameter {} cannot be free", field));
}

void DesignSpace::apply(std::span<const double> x, DesignInputs& inputs) const {
  if (x.size() != entries_.size())
    throw std::invalid_argument(
        fmt::format("a design vector of {} values for {} free parameters", x.size(), entries_.size()));
  using V = Variable;
  auto& design = inputs.vehicle;
  auto& flight = inputs.flight;
  auto& plan = flight.plan;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const auto& e = entries_[i];
    const double v = x[i];
    if (e.stage >= 0) {
      auto& stage = design.stages[static_cast<std::size_t>(e.stage)];
      switch (e.variable) {
        case V::chamber_pressure: stage.chamber_pressure_Pa = bar_to_Pa(v); break;
        case V::exit_pressure: stage.exit_pressure_Pa = bar_to_Pa(v); break;
        case V::stage_diameter: stage.diameter_m = v; break;
        case V::exit_diameter: stage.exit_diameter_m = v; break;
        case V::burn_time: stage.burn_time_s = v; break;
        case V::coast_time: stage.coast_time_s = v; break;
        case V::mixture_ratio: stage.mixture_ratio = v; break;
        case V::pitch:
          flight.mission.pitch_deg[static_cast<std::size_t>(e.stage)][static_cast<std::size_t>(e.index)] = v;
          break;
        default: break;  // a reuse field: not in a stage
      }
      continue;
    }
    switch (e.variable) {
      case V::boostback_time: plan.boostback_time_s = v; break;
      case V::boostback_pitch: plan.boostback_pitch_rad = deg_to_rad(v); break;
      case V::yaw: plan.yaw_rad = deg_to_rad(v); break;
      case V::reentry_start_altitude: plan.reentry_start_altitude_m = v; break;
      case V::reentry_end_altitude: plan.reentry_end_altitude_m = v; break;
      case V::landing_burn_start_altitude:  // fixed by the vector: flown as given, not solved
        plan.solve_landing_burn_start = false;
        plan.landing_burn_start_altitude_m = v;
        break;
      case V::landing_downrange: plan.landing_downrange_m = v; break;
      case V::velocity_reduction_time: plan.velocity_reduction_time_s = v; break;
      default: break;  // a stage field: not in the reuse block
    }
  }
  for (std::size_t k = 1; k < design.stages.size(); ++k)
    if (k < inputs.diameter_of_stage_below.size() && inputs.diameter_of_stage_below[k])
      design.stages[k].diameter_m = design.stages[k - 1].diameter_m;
}

}  // namespace srlv::problem
