#pragma once
// The exit status of every srlv executable (DESIGN.md), and the one place that turns an exception
// escaping a main into its status and its message on stderr.
//   0  success
//   1  an internal error (a bug): anything that is not one of the others
//   2  bad input: an InputError (config::ConfigError among them), whose message names the file, line
//      and field, or the option
// The contract reserves more, returned by no executable yet: 3, a campaign or study that finished
// with no design meeting the requirements; 4, the environment failed the run (disk full,
// permission, a service that cannot start); 130 and 143, stopped by SIGINT and SIGTERM.
#include <exception>
#include <functional>
#include <string>

namespace srlv::wire {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

int exit_status_of(const std::exception& e);
int exit_status_of(std::exception_ptr e);  // kExitOk for none; an exception not of std::exception: kExitFailure

// What an executable writes before the message of an exception: "<prefix>: <what()>\n" on stderr.
struct ErrorPrefixes {
  std::string bad_input;  // srlv: "error"
  std::string internal;   // srlv: "internal error"; the services: their name
};

// Runs a main's body and returns its status. A std::exception escaping it is printed with its
// prefix and mapped by exit_status_of; any other exception is not caught (a bug: it aborts).
int run_main(const std::function<int()>& body, const ErrorPrefixes& prefixes);

}  // namespace srlv::wire
