#pragma once
// What every kind of report shares: reading the folder's JSON and CSV files, the page, its plots,
// and the helpers that turn a JSON object into a table. Internal to services/report.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "html.hpp"
#include "plot.hpp"

namespace srlv::report {

namespace fs = std::filesystem;

// A JSON file of the folder; nothing when it is missing. A file that is not JSON throws InputError
// naming it.
std::optional<nlohmann::json> read_json(const fs::path& path);

// A numeric CSV with a header line (the folder's time histories, generations.csv, reuse_front.csv):
// column by name; an empty or unparsable field reads as NaN.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;
  // The column of that name, or nothing.
  const std::vector<double>* column(std::string_view name) const;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};
std::optional<CsvTable> read_csv(const fs::path& path);

// A JSON pointer's reference token: "~" and "/" escaped (RFC 6901).
std::string pointer_token(std::string_view key);

// One table row per field: a label (with its unit) and the figure at pointer `prefix + "/" + key`.
struct FieldRow {
  std::string label, key;
  int decimals = 2;
};
Table field_table(const nlohmann::json& document, const std::string& source, const std::string& prefix,
                  const std::vector<FieldRow>& rows);

// The page of one results folder and its plots (drawn when added).
class ReportBuilder {
 public:
  ReportBuilder(fs::path dir, std::string title);
  Page& page() { return page_; }
  const fs::path& dir() const { return dir_; }
  // Adds a plot at this place of the page; the plots are drawn together when the page is written.
  void plot(Plot plot);
  // Draws the plots, writes DIR/report.html and returns its path.
  fs::path write();

 private:
  fs::path dir_;
  Page page_;
  std::vector<Plot> plots_;
};

// The kinds of folder and their pages (one function per kind; the flight section is shared by the
// campaign and simulate pages).
struct FlightSectionInputs {
  fs::path histories_dir;                // the phase CSVs (stage*_*.csv, descent_*.csv)
  std::optional<nlohmann::json> flight;  // flight.json
  std::string flight_source;             // its name relative to the report, for the tables
  fs::path config_path;                  // the design flown (limits, site); empty: unknown
};
void flight_section(ReportBuilder& report, const FlightSectionInputs& inputs);

void campaign_page(ReportBuilder& report);
void simulate_page(ReportBuilder& report);
void study_page(ReportBuilder& report);
void sweep_page(ReportBuilder& report);
void sensitivity_page(ReportBuilder& report);
void montecarlo_page(ReportBuilder& report);

}  // namespace srlv::report
