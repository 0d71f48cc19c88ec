#pragma once
// A config file parsed from Protobuf text format, with the line of every field, so that every error
// names the file, the line and the field (DESIGN.md contracts). The text comes from the caller
// (read_config_file reads it, bounded); parsing reads no files.

#include <google/protobuf/text_format.h>

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "srlv/config.pb.h"
#include "srlv/core/error.hpp"

namespace srlv::config {

// A bad config: bad input that names the file, the line and the field ("file:line: field: message");
// the command prints what() and exits with status 2.
class ConfigError : public InputError {
 public:
  ConfigError(const std::string& file, int line, const std::string& field, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
};

// The text of a config file: a regular file of at most max_bytes (16 MB); a device (/dev/zero), a
// FIFO, a directory or a larger file is a ConfigError, never an unbounded read.
inline constexpr std::size_t kMaxConfigBytes = 16u << 20;
std::string read_config_file(const std::string& path, std::size_t max_bytes = kMaxConfigBytes);

// One step of a path to a field: its name and, for a repeated field, the index.
struct PathStep {
  std::string_view field;
  int index = -1;
};
using FieldPath = std::vector<PathStep>;

std::string to_string(const FieldPath& path);  // e.g. "stage[2].exit_pressure_bar"

class Document {
 public:
  // Parses `text`; throws ConfigError at the first syntax error, unknown field or bad value, or a
  // numeric field out of its range (ranges.hpp: NaN and inf too).
  static std::unique_ptr<Document> parse(std::string_view text, std::string file_name);

  // A document made in memory (a design filled in by the optimiser): no lines to point at.
  static std::unique_ptr<Document> from_config(Config config, std::string name);

  const Config& config() const { return config_; }
  const std::string& file_name() const { return file_name_; }

  // The 1-based line of the field at `path`, or of its closest enclosing field that is in the file.
  int line_of(const FieldPath& path) const;

  // Throws ConfigError for the field at `path`.
  [[noreturn]] void fail(const FieldPath& path, const std::string& message) const;

 private:
  Document() = default;
  Config config_;
  std::string file_name_;
  google::protobuf::TextFormat::ParseInfoTree locations_;
};

}  // namespace srlv::config
