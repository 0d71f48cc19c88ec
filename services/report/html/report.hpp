#pragma once
// `srlv report DIR`: one HTML page per results folder (README, "srlv report"). Detects what DIR
// holds and writes DIR/report.html (self-contained: inline CSS, the plots as embedded SVG, no
// script, no network) with every plotted series as a CSV in DIR/report/.

#include <filesystem>
#include <optional>
#include <string>

namespace srlv::report {

enum class FolderKind { campaign, study, sweep, sensitivity, montecarlo, simulate };

std::string folder_kind_name(FolderKind kind);

// What the folder holds, by the files its command writes (study.json, sweep.json,
// sensitivity.json, montecarlo.json, optimum.json or generations.csv, flight.json or a stage's
// time history); nothing when it is none of them.
std::optional<FolderKind> detect_folder_kind(const std::filesystem::path& dir);

struct WrittenReport {
  FolderKind kind;
  std::filesystem::path html;
};

// Writes DIR/report.html; throws InputError when DIR is not a results folder or a file of it is
// not what its command writes.
WrittenReport write_report(const std::filesystem::path& dir);

}  // namespace srlv::report
