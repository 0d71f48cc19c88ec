#pragma once
// The plots of a report, drawn by gnuplot's svg terminal: each with a title, axis labels with units
// and a legend; every plotted series also written as a CSV beside the report (DIR/report/NAME.csv),
// the SVG as DIR/report/NAME.svg and embedded in the page.

#include <filesystem>
#include <string>
#include <vector>

namespace srlv::report {

// A curve or a set of points.
struct Series {
  enum class Style { lines, points, linespoints, steps };
  std::string label;
  std::vector<double> x, y;
  Style style = Style::lines;
  bool dashed = false;
  bool labelled = false;  // each point also carries the series' label on the graph
};

// A set of boxes of one legend entry: bars of a bar chart, the bins of a histogram, the arms of a
// tornado chart. Box k spans [x_low, x_high] x [y_low, y_high]; `category` names it in the CSV and
// `value` is what it stands for (its height, or its width in a horizontal chart).
struct Boxes {
  std::string label;
  std::vector<std::string> category;
  std::vector<double> value, x_low, x_high, y_low, y_high;
  void add(std::string name, double v, double x0, double x1, double y0, double y1);
};

// A horizontal or vertical line across the graph: a path-constraint limit, a nominal value.
struct ReferenceLine {
  std::string label;
  double at = 0;
  bool vertical = false;
};

struct Tic {
  double at;
  std::string label;
};

struct Plot {
  std::string name;  // file stem: DIR/report/NAME.csv and .svg
  std::string title, x_label, y_label;
  // The CSV's column names of x and y (with units), e.g. "downrange_km", "altitude_km".
  std::string x_column, y_column;
  std::vector<Series> series;
  std::vector<Boxes> boxes;
  std::vector<ReferenceLine> lines;
  std::vector<Tic> x_tics, y_tics;  // empty: gnuplot's own
  bool y_from_zero = false;         // the y axis starts at 0 (bars, accelerations, pressures)
  bool equal_axes = false;          // the same scale on both axes (a ground track)
  int width_px = 1000, height_px = 480;
};

struct RenderedPlot {
  std::string name, title;
  std::string svg;       // the SVG document gnuplot wrote (empty: not drawn)
  std::string csv_href;  // relative to the report: "report/NAME.csv"
  std::string problem;   // why it is not drawn, when it is not
};

// Keeps at most `max_points` of a curve, evenly spread, the first and last kept: the page stays
// small, the CSV holds what is drawn.
Series thinned(Series s, std::size_t max_points);

// Writes the CSVs, runs gnuplot once for all the plots and reads back their SVGs. Without gnuplot,
// or when it fails, every plot comes back undrawn with the reason (the CSVs are still written).
std::vector<RenderedPlot> render_plots(const std::vector<Plot>& plots, const std::filesystem::path& report_dir);

// Writes `script` as DIR/NAME.gp and runs gnuplot on it in DIR (the commands' PNG plots beside their
// data files); a failure is a warning (the data files are there), not an error.
void run_gnuplot(const std::string& dir, const std::string& name, const std::string& script);

}  // namespace srlv::report
