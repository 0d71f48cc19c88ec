// The HTML page of a report (html.hpp).
#include "html.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "plot.hpp"

namespace srlv::report {
namespace {

// Printable on A4 and readable on a screen; no web fonts, no network.
constexpr const char* kStyle = R"(
body { font-family: sans-serif; max-width: 1000px; margin: 1.5em auto; padding: 0 1em; color: #1a1a1a;
       line-height: 1.4; }
h1 { font-size: 1.6em; border-bottom: 2px solid #333; padding-bottom: .2em; }
h2 { font-size: 1.3em; margin-top: 1.6em; border-bottom: 1px solid #aaa; }
h3 { font-size: 1.1em; }
table { border-collapse: collapse; margin: .6em 0 1em; font-size: .9em; }
th, td { border: 1px solid #bbb; padding: .2em .5em; }
th { background: #eee; text-align: left; }
td.n { text-align: right; font-variant-numeric: tabular-nums; }
.verdict { padding: .5em .8em; margin: .6em 0; border-left: 6px solid; }
.good { background: #e8f5e9; border-color: #2e7d32; }
.bad { background: #fdecea; border-color: #c62828; }
figure { margin: 1em 0; page-break-inside: avoid; break-inside: avoid; }
figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: .85em; color: #444; }
@media print { body { max-width: none; } a { color: inherit; } }
)";

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

}  // namespace

std::string escape_html(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string number_text(double value, int decimals) {
  if (!std::isfinite(value)) return "n/a";
  return fmt::format("{:.{}f}", value, decimals);
}

Table::Table(std::vector<std::string> header, std::string source)
    : header_(std::move(header)), source_(std::move(source)) {}

Cell Table::text(std::string text) { return {std::move(text), {}, {}}; }
Cell Table::link(std::string text, std::string href) { return {std::move(text), {}, std::move(href)}; }

Cell Table::figure(const nlohmann::json& document, const std::string& pointer, int decimals) {
  const nlohmann::json::json_pointer p(pointer);
  if (!document.contains(p) || !document.at(p).is_number()) return text("n/a");
  return {number_text(document.at(p).get<double>(), decimals), pointer, {}};
}

Cell Table::yes_no(const nlohmann::json& document, const std::string& pointer) {
  const nlohmann::json::json_pointer p(pointer);
  if (!document.contains(p) || !document.at(p).is_boolean()) return text("n/a");
  return {document.at(p).get<bool>() ? "yes" : "no", pointer, {}};
}

void Table::add_row(std::vector<Cell> row) { rows_.push_back(std::move(row)); }

std::string Table::html() const {
  std::string out =
      source_.empty() ? "<table>\n<tr>" : fmt::format("<table data-source=\"{}\">\n<tr>", escape_html(source_));
  for (const auto& h : header_) out += "<th>" + escape_html(h) + "</th>";
  out += "</tr>\n";
  for (const auto& row : rows_) {
    out += "<tr>";
    for (const auto& c : row) {
      const bool numeric = !c.json_pointer.empty() && c.text != "yes" && c.text != "no";
      out += numeric ? "<td class=\"n\"" : "<td";
      if (!c.json_pointer.empty()) out += fmt::format(" data-json=\"{}\"", escape_html(c.json_pointer));
      out += '>';
      out += c.href.empty() ? escape_html(c.text)
                            : fmt::format("<a href=\"{}\">{}</a>", escape_html(c.href), escape_html(c.text));
      out += "</td>";
    }
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

Page::Page(std::string title) : title_(std::move(title)) {}

void Page::heading(std::string_view text) { body_ += "<h2>" + escape_html(text) + "</h2>\n"; }
void Page::subheading(std::string_view text) { body_ += "<h3>" + escape_html(text) + "</h3>\n"; }
void Page::paragraph(std::string_view text) { body_ += "<p>" + escape_html(text) + "</p>\n"; }

void Page::verdict(bool good, std::string_view text) {
  body_ += fmt::format("<p class=\"verdict {}\">{}</p>\n", good ? "good" : "bad", escape_html(text));
}

void Page::table(const Table& table) { body_ += table.html(); }

void Page::figure(const RenderedPlot& plot) { body_ += figure_html(plot); }

std::string figure_html(const RenderedPlot& plot) {
  if (plot.svg.empty()) {
    return fmt::format("<p class=\"verdict bad\">Plot '{}' not drawn: {} (its data: <a href=\"{}\">{}</a>)</p>\n",
                       escape_html(plot.title), escape_html(plot.problem), escape_html(plot.csv_href),
                       escape_html(plot.csv_href));
  }
  return fmt::format(
      "<figure id=\"plot-{0}\"><img alt=\"{1}\" src=\"data:image/svg+xml;base64,{2}\">"
      "<figcaption>{1} (the data: <a href=\"{3}\">{3}</a>)</figcaption></figure>\n",
      escape_html(plot.name), escape_html(plot.title), base64(plot.svg), escape_html(plot.csv_href));
}

void Page::figures(const std::vector<RenderedPlot>& plots) {
  for (const auto& p : plots) figure(p);
}

void Page::raw_html(std::string html) { body_ += std::move(html); }

std::string Page::html() const {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta "
      "charset=\"utf-8\">\n<title>{0}</title>\n<style>{1}</style>\n</head>\n"
      "<body>\n<h1>{0}</h1>\n{2}</body>\n</html>\n",
      escape_html(title_), kStyle, body_);
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << text;
  f.close();
  if (!f) throw std::runtime_error("cannot write " + path);
}

}  // namespace srlv::report
