#pragma once
// The valid range of every numeric config field (issue 14, section 4): one table, checked by one
// function at load time (Document::parse), so that a value that would hang, crash or give non-finite
// output is refused with file:line:field and exit status 2 before any model runs. NaN and inf are
// refused everywhere (no field allows them). The readers (read_*.cpp) keep the checks that involve
// several fields (exit below chamber pressure, reuses within launches) or data (a propellant's
// tables).

#include <google/protobuf/descriptor.h>

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "srlv/config/document.hpp"

namespace srlv::config {

struct FieldRange {
  std::string_view field;  // "Message.field" of idl/srlv/config.proto (package left out)
  double min;
  double max;
  bool min_open = false;  // min itself is refused: (min, ...
  bool max_open = false;  // max itself is refused: ..., max)
  std::string_view why;   // where the bound comes from, printed with the error
};

// The table. A Parameter field's range applies to its value, min and max.
std::span<const FieldRange> field_ranges();

// The range of a field of config.proto, or nullptr.
const FieldRange* find_range(const google::protobuf::FieldDescriptor& field);

// The first numeric field a config (or any message of config.proto) sets, in any message, repeated
// or nested, that is out of its range: its path (a Parameter's value or bound by its holder,
// "stage[0].burn_time_s") and why ("5 is out of range: must be in [1, 64] (engines of a stage)").
struct RangeViolation {
  FieldPath path;
  std::string message;
};
std::optional<RangeViolation> first_out_of_range(const google::protobuf::Message& config);

// Throws ConfigError (file, line and path of the first field out of its range) for any numeric field
// the document sets.
void check_ranges(const Document& doc);

}  // namespace srlv::config
