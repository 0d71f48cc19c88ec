// srlv report DIR [--open]: writes DIR/report.html, one self-contained page of what the results
// folder holds (services/report), and prints its path; --open shows it in the desktop's browser.
#include <fmt/format.h>

#include <cstdlib>
#include <iostream>

#include "commands.hpp"
#include "report.hpp"

namespace srlv::cli {

void add_report_command(CLI::App& app) {
  struct Options {
    std::string dir;
    bool open = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "report",
      "Write DIR/report.html: one page of plots and tables of a results folder (optimize, study, sweep, "
      "sensitivity, montecarlo, simulate)");
  cmd->add_option("dir", o->dir, "The results folder")->required();
  cmd->add_flag("--open", o->open, "Open the page in the desktop's browser (xdg-open)");
  cmd->callback([o] {
    const auto written = report::write_report(o->dir);
    std::cout << written.html.string() << '\n';
    if (o->open) {
      std::string quoted = "'";
      for (char c : written.html.string()) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      const std::string command = "xdg-open " + quoted + "' >/dev/null 2>&1 &";
      if (std::system(command.c_str()) != 0)
        std::cerr << "warning: could not open a browser (xdg-open); the page is " << written.html.string() << '\n';
    }
  });
}

}  // namespace srlv::cli
