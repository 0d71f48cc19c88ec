// The plots of a report (plot.hpp): a CSV, a gnuplot script (the data inline, so that it runs
// again alone: `gnuplot NAME.gp` in DIR/report) and the SVG gnuplot draws, per plot. One gnuplot
// process per plot, so that a plot gnuplot refuses does not take the others with it.
#include "plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace srlv::report {
namespace fs = std::filesystem;
namespace {

// A gnuplot string literal: single quotes, a quote doubled.
std::string gp_string(std::string_view text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// A CSV field: quoted when it holds a comma or a quote.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string value_text(double v) { return fmt::format("{:.9g}", v); }

bool drawable(const Series& s) {
  for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) return true;
  return false;
}

std::string csv_text(const Plot& p) {
  std::string out = fmt::format("series,{},{}", csv_field(p.x_column), csv_field(p.y_column));
  if (!p.boxes.empty()) out += ",category,x_low,x_high,y_low,y_high";
  out += '\n';
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      out += fmt::format("{},{},{}{}\n", csv_field(s.label), value_text(s.x[i]), value_text(s.y[i]),
                         p.boxes.empty() ? "" : ",,,,,");
  for (const auto& b : p.boxes)
    for (std::size_t i = 0; i < b.value.size(); ++i)
      out += fmt::format("{},{},{},{},{},{},{},{}\n", csv_field(b.label), value_text((b.x_low[i] + b.x_high[i]) / 2),
                         value_text(b.value[i]), csv_field(b.category[i]), value_text(b.x_low[i]),
                         value_text(b.x_high[i]), value_text(b.y_low[i]), value_text(b.y_high[i]));
  return out;
}

std::string tics_text(const std::vector<Tic>& tics) {
  std::string out = "(";
  for (std::size_t i = 0; i < tics.size(); ++i)
    out += fmt::format("{}{} {}", i ? ", " : "", gp_string(tics[i].label), value_text(tics[i].at));
  return out + ")";
}

// Colours that print and read apart: the colour-blind-safe palette of Okabe and Ito (2008), then
// Tableau's 20 for the many elements of a stacked bar.
constexpr const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9",
                                    "#000000", "#F0E442", "#1F77B4", "#AEC7E8", "#FF7F0E", "#FFBB78",
                                    "#2CA02C", "#98DF8A", "#D62728", "#FF9896", "#9467BD", "#C5B0D5",
                                    "#8C564B", "#C49C94", "#E377C2", "#F7B6D2", "#7F7F7F", "#BCBD22"};
constexpr int kColourCount = sizeof(kColours) / sizeof(kColours[0]);
constexpr const char* kLimitColour = "#C62828";

std::string script_text(const Plot& p) {
  // Alone or after other plots in the same gnuplot: nothing of theirs (ranges, arrows, data) carries over.
  std::string gp = fmt::format(
      "reset session\nset terminal svg size {},{} font 'sans,12' background rgb 'white' noenhanced\nset output {}\n",
      p.width_px, p.height_px, gp_string(p.name + ".svg"));
  gp += fmt::format(
      "set title {}\nset xlabel {}\nset ylabel {}\nset grid\nset key outside right top box font ',10' spacing 0.9\n",
      gp_string(p.title), gp_string(p.x_label), gp_string(p.y_label));
  gp += "set style fill solid 0.85 border rgb '#333333'\n";
  if (!p.x_tics.empty()) gp += "set xtics " + tics_text(p.x_tics) + "\n";
  if (!p.y_tics.empty()) gp += "set ytics " + tics_text(p.y_tics) + "\n";
  if (p.equal_axes) gp += "set size ratio -1\n";
  // The y range holds the data and every limit drawn across it.
  double y_max = -INFINITY;
  for (const auto& s : p.series)
    for (double v : s.y)
      if (std::isfinite(v)) y_max = std::max(y_max, v);
  for (const auto& b : p.boxes)
    for (double v : b.y_high) y_max = std::max(y_max, v);
  bool limit_above = false;
  for (const auto& l : p.lines)
    if (!l.vertical && l.at > y_max) y_max = l.at, limit_above = true;
  if (p.y_from_zero || limit_above)
    gp += fmt::format("set yrange [{}:{}]\n", p.y_from_zero ? "0" : "*", limit_above ? value_text(y_max * 1.08) : "*");
  int block = 0;
  std::vector<std::string> clauses;
  int colour = 0;
  for (const auto& s : p.series) {
    if (!drawable(s)) continue;
    gp += fmt::format("$s{} << EOD\n", block);
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) gp += value_text(s.x[i]) + ' ' + value_text(s.y[i]) + '\n';
    gp += "EOD\n";
    const char* style = s.style == Series::Style::points        ? "points pt 7 ps 1.2"
                        : s.style == Series::Style::linespoints ? "linespoints lw 2 pt 7 ps 0.7"
                        : s.style == Series::Style::steps       ? "steps lw 2"
                                                                : "lines lw 2";
    clauses.push_back(fmt::format("$s{} using 1:2 with {} lc rgb '{}'{} title {}", block, style,
                                  kColours[colour % kColourCount], s.dashed ? " dt 2" : "", gp_string(s.label)));
    if (s.labelled)
      clauses.push_back(fmt::format("$s{} using 1:2:({}) with labels offset char 1,0.8 left noenhanced notitle", block,
                                    gp_string(s.label)));
    ++block, ++colour;
  }
  // Points alone would sit on the border, where autoscaling puts the extremes.
  if (p.boxes.empty() &&
      std::all_of(p.series.begin(), p.series.end(), [](const Series& s) { return s.style == Series::Style::points; }))
    gp += "set offsets graph 0.08, graph 0.2, graph 0.1, graph 0.1\n";
  for (const auto& b : p.boxes) {
    if (b.value.empty()) continue;
    gp += fmt::format("$b{} << EOD\n", block);
    for (std::size_t i = 0; i < b.value.size(); ++i)
      gp += fmt::format("{} {} {} {} {} {}\n", value_text((b.x_low[i] + b.x_high[i]) / 2),
                        value_text((b.y_low[i] + b.y_high[i]) / 2), value_text(b.x_low[i]), value_text(b.x_high[i]),
                        value_text(b.y_low[i]), value_text(b.y_high[i]));
    gp += "EOD\n";
    clauses.push_back(fmt::format("$b{} using 1:2:3:4:5:6 with boxxyerror lc rgb '{}' title {}", block,
                                  kColours[colour % kColourCount], gp_string(b.label)));
    ++block, ++colour;
  }
  for (const auto& l : p.lines) {
    gp += l.vertical
              ? fmt::format(
                    "set arrow from first {0}, graph 0 to first {0}, graph 1 nohead lc rgb '{1}' dt 2 lw 2 front\n",
                    value_text(l.at), kLimitColour)
              : fmt::format(
                    "set arrow from graph 0, first {0} to graph 1, first {0} nohead lc rgb '{1}' dt 2 lw 2 front\n",
                    value_text(l.at), kLimitColour);
    clauses.push_back(fmt::format("NaN with lines lc rgb '{}' dt 2 lw 2 title {}", kLimitColour, gp_string(l.label)));
  }
  gp += "plot ";
  for (std::size_t i = 0; i < clauses.size(); ++i) gp += (i ? ", \\\n     " : "") + clauses[i];
  return gp + "\nunset output\n";
}

bool has_data(const Plot& p) {
  for (const auto& s : p.series)
    if (drawable(s)) return true;
  for (const auto& b : p.boxes)
    if (!b.value.empty()) return true;
  return false;
}

std::string read_file(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

void Boxes::add(std::string name, double v, double x0, double x1, double y0, double y1) {
  category.push_back(std::move(name));
  value.push_back(v);
  x_low.push_back(x0), x_high.push_back(x1), y_low.push_back(y0), y_high.push_back(y1);
}

Series thinned(Series s, std::size_t max_points) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  if (n <= max_points || max_points < 2) return s;
  Series out{s.label, {}, {}, s.style, s.dashed, s.labelled};
  for (std::size_t k = 0; k < max_points; ++k) {
    const std::size_t i = k * (n - 1) / (max_points - 1);
    out.x.push_back(s.x[i]);
    out.y.push_back(s.y[i]);
  }
  return out;
}

std::vector<RenderedPlot> render_plots(const std::vector<Plot>& plots, const fs::path& report_dir) {
  fs::create_directories(report_dir);
  const bool have_gnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  // Every script first, then one gnuplot for them all (a process start per plot costs more than the
  // drawing); a plot that did not come out is drawn again alone, for its own error.
  std::string scripts;
  for (const auto& p : plots) {
    std::ofstream(report_dir / (p.name + ".csv")) << csv_text(p);
    fs::remove(report_dir / (p.name + ".svg"));
    if (!has_data(p) || !have_gnuplot) continue;
    std::ofstream(report_dir / (p.name + ".gp")) << script_text(p);
    scripts += ' ' + shell_quoted(p.name + ".gp");
  }
  if (!scripts.empty()) {
    const std::string command =
        fmt::format("cd {} && gnuplot{} > /dev/null 2>&1", shell_quoted(report_dir.string()), scripts);
    if (std::system(command.c_str()) != 0) {
      // Drawn again one by one below.
    }
  }
  std::vector<RenderedPlot> out;
  for (const auto& p : plots) {
    RenderedPlot r{p.name, p.title, {}, "report/" + p.name + ".csv", {}};
    const fs::path svg = report_dir / (p.name + ".svg");
    if (!has_data(p)) {
      r.problem = "no data to plot";
    } else if (!have_gnuplot) {
      r.problem = "gnuplot is not installed";
    } else if (r.svg = fs::exists(svg) ? read_file(svg) : std::string(); r.svg.find("</svg>") != std::string::npos) {
      // Drawn by the shared gnuplot.
    } else {
      const std::string log = p.name + ".gp.log";
      const std::string command = fmt::format("cd {} && gnuplot {} > {} 2>&1", shell_quoted(report_dir.string()),
                                              shell_quoted(p.name + ".gp"), shell_quoted(log));
      const int status = std::system(command.c_str());
      r.svg = fs::exists(svg) ? read_file(svg) : std::string();
      if (status != 0 || r.svg.find("</svg>") == std::string::npos) {
        r.svg.clear();
        r.problem = "gnuplot failed: " + read_file(report_dir / log);
      } else {
        fs::remove(report_dir / log);
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

void run_gnuplot(const std::string& dir, const std::string& name, const std::string& script) {
  std::ofstream(fs::path(dir) / (name + ".gp")) << script;
  const std::string command = fmt::format("cd '{}' && gnuplot {}.gp", dir, name);
  if (std::system(command.c_str()) != 0)
    std::cerr << "warning: gnuplot failed: no plots (the data files and " << name << ".gp are there)\n";
}

}  // namespace srlv::report
