#pragma once
// The command-line edge shared by the DDS executables (srlv-coordinator, srlv-evaluator,
// srlv-monitor) and the srlv commands that start evaluator processes (optimize, study, sweep
// --reoptimize, montecarlo --evaluators): the --domain and --security options, and a parse that
// makes bad arguments bad input (exit status 2, as in srlv) and turns DDS Security on before any
// Bus exists.
#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>
#include <string>

#include "bus.hpp"
#include "exit_status.hpp"
#include "srlv/core/build_info.hpp"
#include "srlv/core/error.hpp"

namespace srlv::wire {

// The largest domain id DDSI-RTPS's default port mapping puts on UDP ports (7400 + 250 x domain plus
// the unicast offsets stays below 65536).
inline constexpr int kMaxDomain = 232;
// The largest domain id a secured participant can join: Cyclone DDS's governance and permissions
// parsers refuse a domain id above 230 (access_control_parser.c, whatever the documents say), so
// deploy/security/make-security.sh grants domains 0 to 230.
inline constexpr int kMaxSecuredDomain = 230;

inline CLI::Option* add_domain_option(CLI::App& app, int& domain, const std::string& what = "DDS domain id") {
  return app
      .add_option("--domain", domain,
                  what + " (0 to " + std::to_string(kMaxDomain) + "; with --security 0 to " +
                      std::to_string(kMaxSecuredDomain) + ")")
      ->check(CLI::Range(0, kMaxDomain));
}

inline CLI::Option* add_security_option(CLI::App& app, std::string& security_dir) {
  return app.add_option("--security", security_dir,
                        "DDS Security folder (deploy/security/make-security.sh): authenticated, access-controlled, "
                        "encrypted and signed; evaluator processes "
                        "started here get it too");
}

// Turns DDS Security on for every Bus this process creates on `domain`, and for the evaluator
// processes it starts (nothing when `security_dir` is empty). Bad input (exit status 2) is an
// InputError: a file of the folder missing, or a domain that Cyclone DDS cannot secure.
inline void use_security_on_domain(const std::string& security_dir, int domain) {
  if (security_dir.empty()) return;
  if (domain > kMaxSecuredDomain)
    throw InputError("--domain " + std::to_string(domain) + " with --security: Cyclone DDS secures domains 0 to " +
                     std::to_string(kMaxSecuredDomain) +
                     " only (its governance parser refuses a larger id); choose one of those");
  use_security(security_dir);
}

// A seed or a count given on the command line: a whole number, not negative (CLI11 reads "-1" into an
// unsigned option as 2^64 - 1 without a word).
inline const CLI::Validator kWholeNumber(
    [](std::string& text) {
      const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
      return digits ? std::string() : "must be a whole number, not negative: " + text;
    },
    "WHOLE");

// The generations of a campaign, when a command overrides its config's.
inline const CLI::Range kGenerations(1, 100000000);

// Parses; on success applies the security folder (on the --domain given, if the app has one) and
// returns nothing, otherwise the exit status.
inline std::optional<int> parse_service_arguments(CLI::App& app, int argc, char** argv, const std::string& security_dir,
                                                  const std::string& name) {
  app.set_version_flag("--version", version_text());
  try {
    app.parse(argc, argv);
    const CLI::Option* domain = app.get_option_no_throw("--domain");
    use_security_on_domain(security_dir, domain && domain->count() > 0 ? domain->as<int>() : 0);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;  // bad arguments are bad input
  } catch (const InputError& e) {
    std::cerr << name << ": " << e.what() << '\n';
    return kExitBadInput;
  }
  return std::nullopt;
}

}  // namespace srlv::wire
