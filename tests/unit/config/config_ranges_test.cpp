// The range table of the config (issue 14, section 4): every numeric field of config.proto has a
// documented range, every value outside it (and NaN, inf) is refused at load with the file, the line
// and the path of the field, and the physical bounds are the ones of their quantities.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "srlv/config/document.hpp"
#include "srlv/config/ranges.hpp"

namespace srlv::config {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;

bool numeric(const FieldDescriptor& f) {
  const auto t = f.cpp_type();
  return t == FieldDescriptor::CPPTYPE_DOUBLE || t == FieldDescriptor::CPPTYPE_FLOAT ||
         t == FieldDescriptor::CPPTYPE_INT32 || t == FieldDescriptor::CPPTYPE_INT64 ||
         t == FieldDescriptor::CPPTYPE_UINT32 || t == FieldDescriptor::CPPTYPE_UINT64;
}

bool integer(const FieldDescriptor& f) {  // a Parameter holds doubles
  return f.cpp_type() != FieldDescriptor::CPPTYPE_DOUBLE && f.cpp_type() != FieldDescriptor::CPPTYPE_FLOAT &&
         f.cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE;
}

// The fields from Config down to a message of the given type (breadth first: the shortest path).
std::vector<const FieldDescriptor*> path_to(const Descriptor* target) {
  struct Node {
    const Descriptor* type;
    std::vector<const FieldDescriptor*> path;
  };
  std::vector<Node> queue = {{Config::descriptor(), {}}};
  std::set<const Descriptor*> seen = {Config::descriptor()};
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const Node node = queue[i];
    if (node.type == target) return node.path;
    for (int k = 0; k < node.type->field_count(); ++k) {
      const FieldDescriptor* f = node.type->field(k);
      if (f->message_type() && seen.insert(f->message_type()).second) {
        auto path = node.path;
        path.push_back(f);
        queue.push_back({f->message_type(), path});
      }
    }
  }
  return {};
}

// Every numeric field reachable from Config: its holder message and the field, and for a field of a
// Parameter the field holding it (its range is the holder's).
std::vector<const FieldDescriptor*> numeric_fields() {
  std::vector<const FieldDescriptor*> out;
  std::set<const Descriptor*> seen;
  std::vector<const Descriptor*> stack = {Config::descriptor()};
  while (!stack.empty()) {
    const Descriptor* type = stack.back();
    stack.pop_back();
    if (!seen.insert(type).second) continue;
    for (int k = 0; k < type->field_count(); ++k) {
      const FieldDescriptor* f = type->field(k);
      if (f->message_type() == Parameter::descriptor())
        out.push_back(f);  // a design variable: its holder's range
      else if (f->message_type())
        stack.push_back(f->message_type());
      else if (numeric(*f))
        out.push_back(f);
    }
  }
  return out;
}

TEST(ConfigRanges, EveryNumericFieldHasADocumentedRange) {
  for (const FieldDescriptor* f : numeric_fields()) {
    const FieldRange* r = find_range(*f);
    ASSERT_NE(r, nullptr) << f->containing_type()->name() << "." << f->name()
                          << " has no range in common/config/src/ranges.cpp";
    EXPECT_TRUE(std::isfinite(r->min) && std::isfinite(r->max) && r->min < r->max) << r->field;
    EXPECT_FALSE(r->why.empty()) << r->field;
  }
}

struct Failure {
  int line = 0;
  std::string field, message;
};

std::optional<Failure> failure_of(const std::string& text) {
  try {
    Document::parse(text, "ranges.pbtxt");
  } catch (const ConfigError& e) {
    return Failure{e.line(), e.field(), e.what()};
  }
  return std::nullopt;
}

// `holder.field: value` at line 3 of a config, inside the blocks that lead to the holder (a Parameter
// field as `field { value: v }`, a repeated one twice so that the second is the bad one).
struct Placed {
  std::string text;
  std::string path;  // as ConfigError names it
};

Placed place(const FieldDescriptor& f, const std::string& value) {
  std::string open, close, path;
  for (const FieldDescriptor* step : path_to(f.containing_type())) {
    open += step->name() + " { ";
    close += " }";
    path += step->name() + (step->is_repeated() ? "[1]." : ".");
  }
  const bool parameter = f.message_type() == Parameter::descriptor();
  const std::string good = parameter ? f.name() + " { value: 1 } " : "";
  const std::string set = parameter ? f.name() + " { value: " + value + " }" : f.name() + ": " + value;
  const std::string before = f.is_repeated() && parameter ? good : "";
  path += f.name() + (f.is_repeated() ? (parameter ? "[2]" : "[1]") : "");  // a fixed Parameter: named by its holder
  return {"# a config\n" + open + "\n" + before + set + "\n" + close + "\n", path};
}

void expect_refused(const FieldDescriptor& f, const std::string& value) {
  const Placed p = place(f, value);
  const auto failure = failure_of(p.text);
  ASSERT_TRUE(failure) << p.text << " was accepted";
  EXPECT_EQ(failure->line, 3) << failure->message;
  EXPECT_EQ(failure->field, p.path) << failure->message;
}

// Each bound of the table is where the check is: just inside passes the range check, just outside,
// NaN and inf fail, at line 3 with the field's path. (The values are the table's own: this tests the
// check, the physical bounds are tested below against their quantities.)
TEST(ConfigRanges, EveryBoundIsCheckedAtTheFieldsLine) {
  for (const FieldDescriptor* f : numeric_fields()) {
    const FieldRange& r = *find_range(*f);
    SCOPED_TRACE(r.field);
    if (r.max >= 1.8e19) continue;  // the whole of a uint64 (a seed): the parser bounds it
    const bool is_int = integer(*f);
    const auto text = [&](double v) { return is_int ? fmt::format("{:.0f}", v) : fmt::format("{:.17g}", v); };
    const double step_min = is_int ? 1 : std::max(std::abs(r.min), 1.0) * 1e-9;
    const double step_max = is_int ? 1 : std::max(std::abs(r.max), 1.0) * 1e-9;
    expect_refused(*f, text(r.min_open ? r.min : r.min - step_min));
    if (r.max < 1e19) expect_refused(*f, text(r.max_open ? r.max : r.max + step_max));  // not past a uint64
    if (!is_int) {
      expect_refused(*f, "nan");
      expect_refused(*f, "inf");
      expect_refused(*f, "-inf");
    }
    // Just inside: no range error for this field (another check may still refuse the snippet).
    for (const double inside : {r.min_open ? r.min + step_min : r.min, r.max_open ? r.max - step_max : r.max}) {
      const Placed p = place(*f, text(inside));
      const auto failure = failure_of(p.text);
      if (failure) {
        EXPECT_EQ(failure->message.find("out of range"), std::string::npos) << failure->message;
      }
    }
  }
}

// The bounds of physical quantities: a latitude is in [-90, 90] deg, an inclination in [0, 180] deg,
// a closed orbit has e < 1, a fraction of thrust is in (0, 1].
TEST(ConfigRanges, PhysicalBounds) {
  const auto site = [](const std::string& lat) {
    return "mission {\n  launch_site {\n    latitude_deg: " + lat + "\n  }\n}\n";
  };
  EXPECT_FALSE(failure_of(site("90")));
  EXPECT_FALSE(failure_of(site("-90")));
  for (const char* bad : {"nan", "-nan", "90.0001", "-91", "inf"}) {
    const auto f = failure_of(site(bad));
    ASSERT_TRUE(f) << bad;
    EXPECT_EQ(f->line, 3);
    EXPECT_EQ(f->field, "mission.launch_site.latitude_deg");
  }
  const auto orbit = [](const std::string& field) { return "mission { target_orbit {\n" + field + "\n} }\n"; };
  EXPECT_FALSE(failure_of(orbit("inclination_deg: 180")));
  EXPECT_TRUE(failure_of(orbit("inclination_deg: 180.5")));
  EXPECT_FALSE(failure_of(orbit("max_eccentricity: 0.999")));
  EXPECT_TRUE(failure_of(orbit("max_eccentricity: 1")));
  EXPECT_TRUE(failure_of("mission { ascent_throttle { fraction: 0 } }"));
  EXPECT_FALSE(failure_of("mission { ascent_throttle { fraction: 1 } }"));
}

// Values that once overflowed or gave non-finite output (issue 14): a programme of 2^31-1 launches
// (signed overflow in the cost sums), a grid-fin coefficient of 1e308 (an infinite force), a uint64
// improvisation count.
TEST(ConfigRanges, ValuesThatOverflowedAreRefused) {
  const auto f1 = failure_of("cost {\n total_launches: 2147483647\n}\n");
  ASSERT_TRUE(f1);
  EXPECT_EQ(f1->line, 2);
  EXPECT_EQ(f1->field, "cost.total_launches");
  EXPECT_NE(f1->message.find("2147483647 is out of range"), std::string::npos) << f1->message;
  EXPECT_TRUE(failure_of("flight { grid_fin_axial_coefficient: 1e308 }"));
  EXPECT_TRUE(failure_of("reuse_optimizer { improvisations: 9223372036854775807 }"));
  EXPECT_FALSE(failure_of("optimizer { seed: 18446744073709551615 }"));  // any seed is a seed
}

// A repeated message and a repeated Parameter: the error names the element and its line.
TEST(ConfigRanges, RepeatedFieldsNameTheirElement) {
  const std::string text =
      "stage { engines: 9 }\n"        // 1
      "stage {\n"                     // 2
      "  pitch_deg { value: 80 }\n"   // 3
      "  pitch_deg { value: nan }\n"  // 4
      "}\n";
  const auto f = failure_of(text);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->line, 4);
  EXPECT_EQ(f->field, "stage[2].pitch_deg[2]");
  const auto g = failure_of("stage { engines: 9 }\nstage {\n engines: 0\n}\n");
  ASSERT_TRUE(g);
  EXPECT_EQ(g->line, 3);
  EXPECT_EQ(g->field, "stage[2].engines");
  const auto h = failure_of(
      "cost {\n propellant_price { propellant: LOX_RP1 fuel_eur_per_kg: 1 }\n propellant_price {\n "
      "oxidizer_eur_per_kg: -1 }\n}\n");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->line, 4);
  EXPECT_EQ(h->field, "cost.propellant_price[2].oxidizer_eur_per_kg");
}

// Parse errors name the line of the token at fault: protobuf reports an unknown enum value at the
// token after it (the next line here), an unknown field of a nested block at its own line.
TEST(ConfigRanges, ParseErrorsNameTheLineOfTheBadToken) {
  for (const char* value : {"BOGUS", "7", "-1"}) {
    const auto f = failure_of(std::string("reuse {\n  mode: ") + value + "\n\n  hardware_mass_fraction: 0.1\n}\n");
    ASSERT_TRUE(f) << value;
    EXPECT_EQ(f->line, 2) << f->message;
    EXPECT_EQ(f->field, "mode") << f->message;
  }
  const auto nested = failure_of("mission {\n  launch_site {\n    name: \"x\"\n    latitud_deg: 3\n  }\n}\n");
  ASSERT_TRUE(nested);
  EXPECT_EQ(nested->line, 4) << nested->message;
  const auto twice = failure_of("cost {\n  year: 2020\n  year: 2021\n}\n");
  ASSERT_TRUE(twice);
  EXPECT_EQ(twice->line, 3) << twice->message;
}

}  // namespace
}  // namespace srlv::config
