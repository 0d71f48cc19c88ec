#pragma once
// A study file (idl/srlv/study.proto) made into its campaigns' problems: the base problem with each
// variant's overrides applied, every bad override a ConfigError naming the study file, the line
// and the override path. Pure: the caller reads the files (the study's and the base's).

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "srlv/config.pb.h"
#include "srlv/config/document.hpp"

namespace srlv::study {

struct PlannedVariant {
  std::string name;
  std::vector<std::pair<std::string, std::string>> overrides;  // path -> value ("(removed)" for remove)
  config::Config config;                                       // the base with the overrides applied
  int line = 0;                                                // where the study file defines it (1-based)
};

struct StudyPlan {
  std::string name;
  std::string base_text;  // the base problem as read (its file's text, or the inline base printed)
  std::vector<PlannedVariant> variants;
  std::optional<int> generations;
  int parallel_campaigns = 2;
};

// Parses the study text (named `study_file` in errors); `read_base(path)` returns the text of the
// base problem's file named in the study (relative to the study file: the caller resolves it).
StudyPlan plan_study(std::string_view study_text, const std::string& study_file,
                     const std::function<std::string(const std::string& path)>& read_base);

// Applies one override to `config` (see study.proto); throws ConfigError(file, line, path, why).
void apply_override(config::Config& config, const std::string& path, const std::string& value, bool remove,
                    const std::string& file, int line);

// The number at a path of the override syntax (a numeric field, or a design parameter's fixed
// value), absent when the config does not set it; a path that names no number is a ConfigError.
struct ConfigNumber {
  double value = 0;
  bool integer = false;  // an integer field (engines, total_launches ...)
};
std::optional<ConfigNumber> number_at(const config::Config& config, const std::string& path, const std::string& file,
                                      int line);

// Sets the number at `path` through apply_override (an integer field takes the nearest integer).
void set_number(config::Config& config, const std::string& path, double value, const std::string& file, int line);

}  // namespace srlv::study
