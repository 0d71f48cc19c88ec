// Detecting a results folder's kind, the shared readers and the page builder (report.hpp,
// report_builder.hpp).
#include "report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "report_builder.hpp"
#include "srlv/core/error.hpp"

namespace srlv::report {

std::string folder_kind_name(FolderKind kind) {
  switch (kind) {
    case FolderKind::campaign: return "campaign";
    case FolderKind::study: return "study";
    case FolderKind::sweep: return "sweep";
    case FolderKind::sensitivity: return "sensitivity";
    case FolderKind::montecarlo: return "montecarlo";
    case FolderKind::simulate: return "simulate";
  }
  return "unknown";
}

std::optional<FolderKind> detect_folder_kind(const fs::path& dir) {
  const auto has = [&](const char* name) { return fs::exists(dir / name); };
  if (has("study.json")) return FolderKind::study;
  if (has("sweep.json")) return FolderKind::sweep;
  if (has("sensitivity.json")) return FolderKind::sensitivity;
  if (has("montecarlo.json")) return FolderKind::montecarlo;
  if (has("optimum.json") || has("generations.csv")) return FolderKind::campaign;
  if (has("flight.json") || has("stage1_burn.csv")) return FolderKind::simulate;
  return std::nullopt;
}

WrittenReport write_report(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(fmt::format("{}: not a directory", dir.string()));
  const auto kind = detect_folder_kind(dir);
  if (!kind)
    throw InputError(fmt::format(
        "{}: not a results folder of srlv optimize, study, sweep, sensitivity, montecarlo or simulate "
        "(none of optimum.json, generations.csv, study.json, sweep.json, sensitivity.json, montecarlo.json, "
        "flight.json, stage1_burn.csv)",
        dir.string()));
  const std::string name = fs::absolute(dir).lexically_normal().filename().string();
  ReportBuilder builder(dir,
                        fmt::format("srlv {} report: {}", folder_kind_name(*kind), name.empty() ? dir.string() : name));
  try {
    switch (*kind) {
      case FolderKind::campaign: campaign_page(builder); break;
      case FolderKind::study: study_page(builder); break;
      case FolderKind::sweep: sweep_page(builder); break;
      case FolderKind::sensitivity: sensitivity_page(builder); break;
      case FolderKind::montecarlo: montecarlo_page(builder); break;
      case FolderKind::simulate: simulate_page(builder); break;
    }
  } catch (const nlohmann::json::exception& e) {  // JSON, but not of its command's contract (README)
    throw InputError(fmt::format("{}: a {} folder whose JSON is not what srlv {} writes: {}", dir.string(),
                                 folder_kind_name(*kind),
                                 *kind == FolderKind::campaign ? "optimize" : folder_kind_name(*kind), e.what()));
  }
  return {*kind, builder.write()};
}

std::optional<nlohmann::json> read_json(const fs::path& path) {
  std::ifstream f(path);
  if (!f) return std::nullopt;
  try {
    return nlohmann::json::parse(f);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not JSON: {}", path.string(), e.what()));
  }
}

const std::vector<double>* CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return &columns[i];
  return nullptr;
}

std::optional<CsvTable> read_csv(const fs::path& path) {
  std::ifstream f(path);
  if (!f) return std::nullopt;
  CsvTable t;
  std::string line;
  if (!std::getline(f, line)) return t;
  std::stringstream head(line);
  for (std::string name; std::getline(head, name, ',');) t.header.push_back(name);
  t.columns.resize(t.header.size());
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    std::size_t begin = 0;
    for (std::size_t c = 0; c < t.header.size(); ++c) {
      const std::size_t end = std::min(line.find(',', begin), line.size());
      const std::string field = line.substr(begin, end - begin);
      char* stop = nullptr;
      const double v = field.empty() ? NAN : std::strtod(field.c_str(), &stop);
      t.columns[c].push_back(field.empty() || (stop && *stop) ? NAN : v);
      begin = std::min(end + 1, line.size());
    }
  }
  return t;
}

std::string pointer_token(std::string_view key) {
  std::string out;
  for (char c : key) out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return out;
}

Table field_table(const nlohmann::json& document, const std::string& source, const std::string& prefix,
                  const std::vector<FieldRow>& rows) {
  Table t({"quantity", "value"}, source);
  for (const auto& r : rows) {
    const std::string pointer = prefix + "/" + pointer_token(r.key);
    const nlohmann::json::json_pointer p(pointer);
    if (!document.contains(p)) continue;
    const auto& v = document.at(p);
    if (v.is_boolean())
      t.add_row({Table::text(r.label), Table::yes_no(document, pointer)});
    else if (v.is_string())
      t.add_row({Table::text(r.label), Table::text(v.get<std::string>())});
    else
      t.add_row({Table::text(r.label), Table::figure(document, pointer, r.decimals)});
  }
  return t;
}

ReportBuilder::ReportBuilder(fs::path dir, std::string title) : dir_(std::move(dir)), page_(std::move(title)) {}

namespace {
// A plot's place in the page until it is drawn.
std::string plot_marker(std::size_t k) { return fmt::format("<!--srlv-plot-{}-->", k); }
}  // namespace

void ReportBuilder::plot(Plot plot) {
  page_.raw_html(plot_marker(plots_.size()));
  plots_.push_back(std::move(plot));
}

fs::path ReportBuilder::write() {
  std::string html = page_.html();
  const auto rendered = render_plots(plots_, dir_ / "report");
  for (std::size_t k = 0; k < rendered.size(); ++k) {
    const auto marker = plot_marker(k);
    const auto at = html.find(marker);
    if (at != std::string::npos) html.replace(at, marker.size(), figure_html(rendered[k]));
  }
  const auto path = dir_ / "report.html";
  write_text_file(path.string(), html);
  return path;
}

}  // namespace srlv::report
