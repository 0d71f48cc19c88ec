#pragma once
// The command-line edge shared by the DDS executables (srlv-coordinator, srlv-evaluator,
// srlv-monitor): the --domain and --security options, and a parse that makes bad arguments bad
// input (exit status 2, as in srlv) and turns DDS Security on before any Bus exists.
#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

#include "bus.hpp"

namespace srlv::wire {

inline void add_domain_option(CLI::App& app, int& domain) {
  app.add_option("--domain", domain, "DDS domain id (0 to 232)")->check(CLI::Range(0, 232));
}

inline void add_security_option(CLI::App& app, std::string& security_dir) {
  app.add_option("--security", security_dir, "DDS Security folder (deploy/security/make-security.sh): authenticated, access-controlled, encrypted and signed");
}

// Parses; on success applies the security folder and returns nothing, otherwise the exit status.
inline std::optional<int> parse_service_arguments(CLI::App& app, int argc, char** argv, const std::string& security_dir, const std::string& name) {
  try {
    app.parse(argc, argv);
    if (!security_dir.empty()) use_security(security_dir);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // bad arguments are bad input
  } catch (const std::invalid_argument& e) {
    std::cerr << name << ": " << e.what() << '\n';
    return 2;
  }
  return std::nullopt;
}

}  // namespace srlv::wire
