#pragma once
// The HTML page of a report: one self-contained file (inline CSS, the plots as embedded SVG images,
// no script, no network), readable offline and printable. Every figure of a table that comes from a
// JSON file of the folder names its source: the table's `data-source` (the file) and the cell's
// `data-json` (a JSON pointer into it), so that a reader, or the browser test, can check the page
// against the files beside it.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace srlv::report {

std::string escape_html(std::string_view text);

// A number as a person reads it: `decimals` after the point (thousands not grouped, so that the
// text is the number); NaN and infinities as "n/a".
std::string number_text(double value, int decimals);

// One cell: its text, and where the figure came from when it is one of a JSON file.
struct Cell {
  std::string text;
  std::string json_pointer;  // empty: not a figure of the source
  std::string href;          // a link, relative to the report
};

// A table whose figures come from `source` (a JSON file of the folder, empty: none).
class Table {
 public:
  Table(std::vector<std::string> header, std::string source = {});
  // A text cell, and a figure read from the source: `pointer` into `document`, shown with
  // `decimals`; a missing or non-numeric value shows as "n/a" (with no pointer).
  static Cell text(std::string text);
  static Cell link(std::string text, std::string href);
  static Cell figure(const nlohmann::json& document, const std::string& pointer, int decimals);
  static Cell yes_no(const nlohmann::json& document, const std::string& pointer);
  void add_row(std::vector<Cell> row);
  bool empty() const { return rows_.empty(); }
  std::string html() const;

 private:
  std::vector<std::string> header_;
  std::string source_;
  std::vector<std::vector<Cell>> rows_;
};

struct RenderedPlot;

// A drawn plot as a figure (the SVG embedded), or the reason it is not drawn and its data's link.
std::string figure_html(const RenderedPlot& plot);

class Page {
 public:
  explicit Page(std::string title);
  void heading(std::string_view text);     // a section (h2)
  void subheading(std::string_view text);  // h3
  void paragraph(std::string_view text);
  // A verdict line: good news or a failure, said in words at the top of a section.
  void verdict(bool good, std::string_view text);
  void table(const Table& table);
  void figure(const RenderedPlot& plot);
  void figures(const std::vector<RenderedPlot>& plots);
  void raw_html(std::string html);
  std::string html() const;

 private:
  std::string title_;
  std::string body_;
};

// Writes `html` to `path` (throws std::runtime_error naming the file when it cannot).
void write_text_file(const std::string& path, const std::string& text);

}  // namespace srlv::report
