#include "srlv/problem/design_space.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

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
  return static_cast<config::Parameter*>(index >= 0 ? r->MutableRepeatedMessage(&m, f, index) : r->MutableMessage(&m, f));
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
        entries_.push_back({stage, f->number(), index});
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
    throw std::invalid_argument(fmt::format("a design vector of {} values for {} free parameters", x.size(), entries_.size()));
  config::Config out = base;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const auto& e = entries_[i];
    Message& m = e.stage >= 0 ? static_cast<Message&>(*out.mutable_stage(e.stage)) : static_cast<Message&>(*out.mutable_reuse());
    auto* p = mutable_parameter_at(m, m.GetDescriptor()->FindFieldByNumber(e.field), e.index);
    p->Clear();
    p->set_value(x[i]);
  }
  return out;
}

}  // namespace srlv::problem
