#include "srlv/study/study.hpp"

#include <fmt/format.h>
#include <google/protobuf/descriptor.h>
#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <set>
#include <type_traits>
#include <utility>

#include "srlv/config/ranges.hpp"
#include "srlv/study.pb.h"

namespace srlv::study {
namespace {

namespace pb = google::protobuf;

struct Step {
  std::string name;
  int index = -1;
};

[[noreturn]] void bad(const std::string& file, int line, const std::string& path, const std::string& why) {
  throw config::ConfigError(file, line, path, why);
}

std::vector<Step> steps_of(const std::string& path, const std::string& file, int line) {
  std::vector<Step> out;
  std::size_t at = 0;
  while (at <= path.size()) {
    const auto end = std::min(path.find('.', at), path.size());
    std::string part = path.substr(at, end - at);
    Step s;
    if (const auto open = part.find('['); open != std::string::npos) {
      if (part.back() != ']') bad(file, line, path, "an index is written [N]");
      const std::string number = part.substr(open + 1, part.size() - open - 2);
      int index = -1;
      const auto [p, ec] = std::from_chars(number.data(), number.data() + number.size(), index);
      if (ec != std::errc() || p != number.data() + number.size() || index < 0)
        bad(file, line, path, "the index '" + number + "' is not a count");
      s.index = index;
      part = part.substr(0, open);
    }
    if (part.empty()) bad(file, line, path, "an empty field name");
    s.name = part;
    out.push_back(s);
    at = end + 1;
  }
  return out;
}

std::string enum_names(const pb::EnumDescriptor* e) {
  std::string out;
  for (int i = 0; i < e->value_count(); ++i)
    if (!e->value(i)->name().ends_with("_UNSET")) out += (out.empty() ? "" : ", ") + e->value(i)->name();
  return out;
}

// Stores `v` in the field: the singular field, or the repeated element at `index`, appended when
// `index` is one past the end. The three Reflection mutators of the field's type name the storage.
template <typename T>
void store(pb::Message& m, const pb::FieldDescriptor* f, int index, T v,
           void (pb::Reflection::*set)(pb::Message*, const pb::FieldDescriptor*, T) const,
           void (pb::Reflection::*set_repeated)(pb::Message*, const pb::FieldDescriptor*, int, T) const,
           void (pb::Reflection::*add)(pb::Message*, const pb::FieldDescriptor*, T) const) {
  const auto* r = m.GetReflection();
  if (!f->is_repeated())
    (r->*set)(&m, f, std::move(v));
  else if (index == r->FieldSize(m, f))
    (r->*add)(&m, f, std::move(v));
  else
    (r->*set_repeated)(&m, f, index, std::move(v));
}

// Sets a scalar (or repeated scalar at `index`, appending at the end) from its text.
void set_scalar(pb::Message& m, const pb::FieldDescriptor* f, int index, const std::string& value,
                const std::string& file, int line, const std::string& path) {
  using R = pb::Reflection;
  // A whole number of the field's type T, its range checked.
  const auto whole_number = [&]<typename T>(std::type_identity<T>) -> T {
    long long v = 0;
    const auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (ec != std::errc() || p != value.data() + value.size())
      bad(file, line, path, "wrong type: '" + value + "' is not an integer");
    if (std::is_unsigned_v<T> && v < 0) bad(file, line, path, "must not be negative");
    if (!std::in_range<T>(v)) bad(file, line, path, "out of range");
    return static_cast<T>(v);
  };
  const auto real_number = [&]() {
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size())
      bad(file, line, path, "wrong type: '" + value + "' is not a number");
    return v;
  };
  switch (f->cpp_type()) {
    case pb::FieldDescriptor::CPPTYPE_INT32:
      return store(m, f, index, whole_number(std::type_identity<std::int32_t>{}), &R::SetInt32, &R::SetRepeatedInt32,
                   &R::AddInt32);
    case pb::FieldDescriptor::CPPTYPE_INT64:
      return store(m, f, index, whole_number(std::type_identity<std::int64_t>{}), &R::SetInt64, &R::SetRepeatedInt64,
                   &R::AddInt64);
    case pb::FieldDescriptor::CPPTYPE_UINT32:
      return store(m, f, index, whole_number(std::type_identity<std::uint32_t>{}), &R::SetUInt32, &R::SetRepeatedUInt32,
                   &R::AddUInt32);
    case pb::FieldDescriptor::CPPTYPE_UINT64:
      return store(m, f, index, whole_number(std::type_identity<std::uint64_t>{}), &R::SetUInt64, &R::SetRepeatedUInt64,
                   &R::AddUInt64);
    case pb::FieldDescriptor::CPPTYPE_DOUBLE:
      return store(m, f, index, real_number(), &R::SetDouble, &R::SetRepeatedDouble, &R::AddDouble);
    case pb::FieldDescriptor::CPPTYPE_FLOAT:
      return store(m, f, index, static_cast<float>(real_number()), &R::SetFloat, &R::SetRepeatedFloat, &R::AddFloat);
    case pb::FieldDescriptor::CPPTYPE_BOOL:
      if (value != "true" && value != "false")
        bad(file, line, path, "wrong type: '" + value + "' is not true or false");
      return store(m, f, index, value == "true", &R::SetBool, &R::SetRepeatedBool, &R::AddBool);
    case pb::FieldDescriptor::CPPTYPE_STRING:
      return store(m, f, index, value, &R::SetString, &R::SetRepeatedString, &R::AddString);
    case pb::FieldDescriptor::CPPTYPE_ENUM: {
      const auto* v = f->enum_type()->FindValueByName(value);
      if (!v || v->name().ends_with("_UNSET"))
        bad(file, line, path, "wrong value: '" + value + "' is not one of " + enum_names(f->enum_type()));
      return store(m, f, index, v, &R::SetEnum, &R::SetRepeatedEnum, &R::AddEnum);
    }
    case pb::FieldDescriptor::CPPTYPE_MESSAGE: break;
  }
}

// A message field from its text format; a design parameter (srlv.config.Parameter) from a bare number too.
void set_message(pb::Message& target, const std::string& value, const std::string& file, int line,
                 const std::string& path) {
  target.Clear();
  char* end = nullptr;
  const double number = std::strtod(value.c_str(), &end);
  if (target.GetDescriptor() == config::Parameter::descriptor() && !value.empty() &&
      end == value.c_str() + value.size()) {
    static_cast<config::Parameter&>(target).set_value(number);
    return;
  }
  struct Collector : pb::io::ErrorCollector {
    std::string first;
    void AddError(int, int, const std::string& message) override {
      if (first.empty()) first = message;
    }
  } errors;
  pb::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(value, &target))
    bad(file, line, path,
        "wrong value for a " + target.GetDescriptor()->name() + " (its text format): " + errors.first);
}

bool is_mode(const std::string& path) { return path == "reuse.mode"; }

// What a reuse mode implies (reserved propellant, recovery and refurbishment, f1, complexity):
// cleared so that the new mode's defaults apply.
void clear_mode_defaults(config::Config& c) {
  c.mutable_reuse()->clear_reserved_propellant_fraction();
  c.mutable_cost()->clear_recovery_fraction();
  c.mutable_cost()->clear_refurbishment_fraction();
  c.mutable_cost()->clear_vehicle_complexity_per_stage();
  if (c.cost().has_transcost()) c.mutable_cost()->mutable_transcost()->clear_f1();
}

int line_of(const pb::TextFormat::ParseInfoTree* tree, const pb::FieldDescriptor* f, int index) {
  if (!tree) return 0;
  const auto location = tree->GetLocation(f, index);
  return location.line + 1;
}

// A config path in the override syntax, indices from 0 ("stage[0].engines"; config::to_string
// counts from 1, as people do in a config file).
std::string override_path(const config::FieldPath& path) {
  std::string out;
  for (const auto& step : path) {
    if (!out.empty()) out.push_back('.');
    out.append(step.field);
    if (step.index >= 0) out += fmt::format("[{}]", step.index);
  }
  return out;
}

// The line of the field at `path` inside the message at `tree` (of type `d`), or of its closest
// enclosing field that the text sets; `fallback` when none is.
int line_in(const pb::TextFormat::ParseInfoTree* tree, const pb::Descriptor* d, const config::FieldPath& path,
            int fallback) {
  int line = fallback;
  for (const auto& step : path) {
    const auto* f = tree && d ? d->FindFieldByName(std::string(step.field)) : nullptr;
    if (!f) break;
    const auto location = tree->GetLocation(f, step.index);
    if (location.line < 0) break;
    line = location.line + 1;
    if (f->cpp_type() != pb::FieldDescriptor::CPPTYPE_MESSAGE) break;
    tree = tree->GetTreeForNested(f, step.index);
    d = f->message_type();
  }
  return line;
}

bool valid_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (char ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_' && ch != '.') return false;
  return true;
}

}  // namespace

void apply_override(config::Config& config, const std::string& path, const std::string& value, bool remove,
                    const std::string& file, int line) {
  const auto steps = steps_of(path, file, line);
  pb::Message* m = &config;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const auto& s = steps[k];
    const bool last = k + 1 == steps.size();
    const auto* d = m->GetDescriptor();
    const auto* f = d->FindFieldByName(s.name);
    if (!f) bad(file, line, path, "unknown field '" + s.name + "' in " + d->name());
    const auto* r = m->GetReflection();
    if (f->is_repeated() && s.index < 0)
      bad(file, line, path, "'" + s.name + "' is repeated: name an element, " + s.name + "[N]");
    if (!f->is_repeated() && s.index >= 0) bad(file, line, path, "'" + s.name + "' is not repeated: no index");
    const int size = f->is_repeated() ? r->FieldSize(*m, f) : 0;
    if (f->is_repeated() && s.index > size)
      bad(file, line, path,
          "index " + std::to_string(s.index) + " of '" + s.name + "' (it has " + std::to_string(size) +
              "; the next appends)");
    if (last && remove) {
      if (!f->is_repeated() || s.index >= size)
        bad(file, line, path, "remove: needs an existing element of a repeated field");
      for (int i = s.index; i + 1 < size; ++i) r->SwapElements(m, f, i, i + 1);
      r->RemoveLast(m, f);
      return;
    }
    if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) {
      pb::Message* next = f->is_repeated()
                              ? (s.index == size ? r->AddMessage(m, f) : r->MutableRepeatedMessage(m, f, s.index))
                              : r->MutableMessage(m, f);
      if (last) return set_message(*next, value, file, line, path);
      m = next;
      continue;
    }
    if (!last) bad(file, line, path, "'" + s.name + "' is a value, not a message: nothing inside it");
    set_scalar(*m, f, s.index, value, file, line, path);
  }
}

std::optional<ConfigNumber> number_at(const config::Config& config, const std::string& path, const std::string& file,
                                      int line) {
  const auto steps = steps_of(path, file, line);
  const pb::Message* m = &config;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const auto& s = steps[k];
    const auto* d = m->GetDescriptor();
    const auto* f = d->FindFieldByName(s.name);
    if (!f) bad(file, line, path, "unknown field '" + s.name + "' in " + d->name());
    const auto* r = m->GetReflection();
    if (f->is_repeated() != (s.index >= 0))
      bad(file, line, path,
          "'" + s.name + (f->is_repeated() ? "' is repeated: name an element" : "' is not repeated: no index"));
    if (f->is_repeated() && s.index >= r->FieldSize(*m, f)) return std::nullopt;
    if (!f->is_repeated() && !r->HasField(*m, f)) return std::nullopt;
    if (f->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE) {
      m = f->is_repeated() ? &r->GetRepeatedMessage(*m, f, s.index) : &r->GetMessage(*m, f);
      if (k + 1 == steps.size()) {  // a design parameter: its fixed value
        if (m->GetDescriptor() != config::Parameter::descriptor()) bad(file, line, path, "is a message, not a number");
        const auto& p = static_cast<const config::Parameter&>(*m);
        if (!p.has_value()) bad(file, line, path, "is a free parameter: it needs a fixed value");
        return ConfigNumber{p.value(), false};
      }
      continue;
    }
    if (k + 1 != steps.size()) bad(file, line, path, "'" + s.name + "' is a value, not a message: nothing inside it");
    const int i = s.index;
    const bool rep = f->is_repeated();
    switch (f->cpp_type()) {
      case pb::FieldDescriptor::CPPTYPE_DOUBLE:
        return ConfigNumber{rep ? r->GetRepeatedDouble(*m, f, i) : r->GetDouble(*m, f), false};
      case pb::FieldDescriptor::CPPTYPE_FLOAT:
        return ConfigNumber{rep ? r->GetRepeatedFloat(*m, f, i) : r->GetFloat(*m, f), false};
      case pb::FieldDescriptor::CPPTYPE_INT32:
        return ConfigNumber{static_cast<double>(rep ? r->GetRepeatedInt32(*m, f, i) : r->GetInt32(*m, f)), true};
      case pb::FieldDescriptor::CPPTYPE_INT64:
        return ConfigNumber{static_cast<double>(rep ? r->GetRepeatedInt64(*m, f, i) : r->GetInt64(*m, f)), true};
      case pb::FieldDescriptor::CPPTYPE_UINT32:
        return ConfigNumber{static_cast<double>(rep ? r->GetRepeatedUInt32(*m, f, i) : r->GetUInt32(*m, f)), true};
      case pb::FieldDescriptor::CPPTYPE_UINT64:
        return ConfigNumber{static_cast<double>(rep ? r->GetRepeatedUInt64(*m, f, i) : r->GetUInt64(*m, f)), true};
      default: bad(file, line, path, "is not a number");
    }
  }
  return std::nullopt;
}

bool is_integer_field(const std::string& path, const std::string& file, int line) {
  const auto steps = steps_of(path, file, line);
  const pb::Descriptor* d = config::Config::descriptor();
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const auto* f = d->FindFieldByName(steps[k].name);
    if (!f) bad(file, line, path, "unknown field '" + steps[k].name + "' in " + d->name());
    if (f->cpp_type() != pb::FieldDescriptor::CPPTYPE_MESSAGE) {
      if (k + 1 != steps.size())
        bad(file, line, path, "'" + steps[k].name + "' is a value, not a message: nothing inside it");
      switch (f->cpp_type()) {
        case pb::FieldDescriptor::CPPTYPE_INT32:
        case pb::FieldDescriptor::CPPTYPE_INT64:
        case pb::FieldDescriptor::CPPTYPE_UINT32:
        case pb::FieldDescriptor::CPPTYPE_UINT64: return true;
        case pb::FieldDescriptor::CPPTYPE_DOUBLE:
        case pb::FieldDescriptor::CPPTYPE_FLOAT: return false;
        default: bad(file, line, path, "is not a number");
      }
    }
    d = f->message_type();
    if (k + 1 == steps.size() && d != config::Parameter::descriptor())
      bad(file, line, path, "is a message, not a number");
  }
  return false;
}

void set_number(config::Config& config, const std::string& path, double value, const std::string& file, int line) {
  const std::string text =
      is_integer_field(path, file, line) ? fmt::format("{}", std::llround(value)) : fmt::format("{:.17g}", value);
  apply_override(config, path, text, false, file, line);
}

namespace {

// The study file's text into `study`, with the locations of its fields in `tree` (bad input throws
// ConfigError at the first error's line).
void parse_study_text(std::string_view study_text, const std::string& study_file, Study& study,
                      pb::TextFormat::ParseInfoTree& tree) {
  struct Collector : pb::io::ErrorCollector {
    int line = 0;
    std::string message;
    void AddError(int l, int, const std::string& m) override {
      if (message.empty()) line = l + 1, message = m;
    }
  } errors;
  pb::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  parser.WriteLocationsTo(&tree);
  if (!parser.ParseFromString(std::string(study_text), &study)) bad(study_file, errors.line, "", errors.message);
}

// The study's base problem, from its file (`base`) or inline (`base_config`, checked against the
// config's range table), and its text in `base_text`.
std::unique_ptr<config::Document> read_base_problem(const Study& study, const pb::TextFormat::ParseInfoTree& tree,
                                                    const std::string& study_file,
                                                    const std::function<std::string(const std::string&)>& read_base,
                                                    std::string& base_text) {
  if (study.has_base() == study.has_base_config())
    bad(study_file, 1, "base", "a study names its base problem: base: \"FILE\" or base_config { ... }, one of them");
  if (study.has_base()) {
    base_text = read_base(study.base());
    return config::Document::parse(base_text, study.base());
  }
  pb::TextFormat::PrintToString(study.base_config(), &base_text);
  auto base = config::Document::from_config(study.base_config(), study_file);
  if (const auto out = config::first_out_of_range(base->config())) {
    const auto* field = Study::descriptor()->FindFieldByName("base_config");
    bad(study_file,
        line_in(tree.GetTreeForNested(field, -1), config::Config::descriptor(), out->path, line_of(&tree, field, -1)),
        "base_config." + override_path(out->path), out->message);
  }
  return base;
}

}  // namespace

StudyPlan plan_study(std::string_view study_text, const std::string& study_file,
                     const std::function<std::string(const std::string&)>& read_base) {
  Study study;
  pb::TextFormat::ParseInfoTree tree;
  parse_study_text(study_text, study_file, study, tree);
  const auto* sd = Study::descriptor();
  StudyPlan plan;
  plan.name = study.name();
  const auto base = read_base_problem(study, tree, study_file, read_base, plan.base_text);
  if (study.has_generations()) {
    if (study.generations() < 1)
      bad(study_file, line_of(&tree, sd->FindFieldByName("generations"), -1), "generations", "must be at least 1");
    plan.generations = study.generations();
  }
  if (study.has_parallel_campaigns()) {
    if (study.parallel_campaigns() < 1)
      bad(study_file, line_of(&tree, sd->FindFieldByName("parallel_campaigns"), -1), "parallel_campaigns",
          "must be at least 1");
    plan.parallel_campaigns = study.parallel_campaigns();
  }

  const auto* set_field = Variant::descriptor()->FindFieldByName("set");
  // The study's own overrides, common to every variant, come first (as a piece of its own).
  Variant common;
  *common.mutable_set() = study.set();
  const std::pair<const Variant*, const pb::TextFormat::ParseInfoTree*> common_piece{&common, &tree};
  // One variant from a list of (variant, its parse tree) pieces: the matrix's levels or one named variant.
  const auto build = [&](std::string name,
                         const std::vector<std::pair<const Variant*, const pb::TextFormat::ParseInfoTree*>>& pieces,
                         int line) {
    PlannedVariant v;
    v.name = std::move(name);
    v.line = line;
    v.config = base->config();
    auto all = pieces;
    all.insert(all.begin(), common_piece);
    for (int pass = 0; pass < 2; ++pass)  // the reuse mode first: it clears what it implies
      for (const auto& [piece, t] : all)
        for (int i = 0; i < piece->set_size(); ++i) {
          const auto& o = piece->set(i);
          if (is_mode(o.path()) != (pass == 0)) continue;
          const int at = line_of(t, t == &tree ? Study::descriptor()->FindFieldByName("set") : set_field, i);
          if (!o.has_path()) bad(study_file, at, "set", "an override names its path");
          if (!o.has_value() && !o.remove()) bad(study_file, at, o.path(), "an override has a value (or remove: true)");
          if (is_mode(o.path())) clear_mode_defaults(v.config);
          apply_override(v.config, o.path(), o.value(), o.remove(), study_file, at);
          // The range table of a config file (common/config/src/ranges.cpp) holds for a variant too:
          // the base is in range, so a field out of it now is this override's doing.
          if (const auto out = config::first_out_of_range(v.config))
            bad(study_file, at, override_path(out->path), out->message);
          v.overrides.emplace_back(o.path(), o.remove() ? std::string("(removed)") : o.value());
        }
    return v;
  };
  std::set<std::string> names;
  const auto add = [&](PlannedVariant v) {
    if (!valid_name(v.name))
      bad(study_file, v.line, "name", "'" + v.name + "' cannot name a results folder (letters, digits, '-', '_', '.')");
    if (!names.insert(v.name).second) bad(study_file, v.line, "name", "two variants are named '" + v.name + "'");
    plan.variants.push_back(std::move(v));
  };
  const auto* variant_field = sd->FindFieldByName("variant");
  for (int k = 0; k < study.variant_size(); ++k)
    add(build(study.variant(k).name(), {{&study.variant(k), tree.GetTreeForNested(variant_field, k)}},
              line_of(&tree, variant_field, k)));
  if (study.axis_size() > 0) {
    const auto* axis_field = sd->FindFieldByName("axis");
    const auto* level_field = Axis::descriptor()->FindFieldByName("level");
    for (int a = 0; a < study.axis_size(); ++a)
      if (study.axis(a).level_size() == 0)
        bad(study_file, line_of(&tree, axis_field, a), "axis", "an axis has at least one level");
    std::vector<int> at(static_cast<std::size_t>(study.axis_size()), 0);
    for (;;) {
      std::vector<std::pair<const Variant*, const pb::TextFormat::ParseInfoTree*>> pieces;
      std::string name;
      int line = 0;
      for (int a = 0; a < study.axis_size(); ++a) {
        const int l = at[static_cast<std::size_t>(a)];
        const auto* axis_tree = tree.GetTreeForNested(axis_field, a);
        pieces.emplace_back(&study.axis(a).level(l), axis_tree ? axis_tree->GetTreeForNested(level_field, l) : nullptr);
        name += (a ? "_" : "") + study.axis(a).level(l).name();
        if (a == 0) line = line_of(axis_tree, level_field, l);
      }
      add(build(name, pieces, line));
      int a = study.axis_size() - 1;
      for (; a >= 0; --a) {
        auto& l = at[static_cast<std::size_t>(a)];
        if (++l < study.axis(a).level_size()) break;
        l = 0;
      }
      if (a < 0) break;
    }
  }
  if (plan.variants.empty()) add(build("base", {}, 1));
  return plan;
}

}  // namespace srlv::study
