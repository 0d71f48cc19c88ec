// The exit status of an exception escaping a main (DESIGN.md: 2 bad input, 1 an internal error) and
// what run_main prints for it: the statuses and messages the four executables have always had.
#include <gtest/gtest.h>

#include <exception>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "exit_status.hpp"
#include "srlv/config/document.hpp"
#include "srlv/core/error.hpp"

namespace srlv::wire {
namespace {

TEST(ExitStatus, BadInputIsTwoAndTheRestOne) {
  EXPECT_EQ(exit_status_of(InputError("--out x: exists and is not a folder")), 2);
  EXPECT_EQ(exit_status_of(config::ConfigError("a.pbtxt", 3, "stage[1].engines", "must be at least 1")), 2);
  EXPECT_EQ(exit_status_of(std::runtime_error("a bug")), 1);
  EXPECT_EQ(exit_status_of(std::invalid_argument("a bug of a caller")), 1);
  EXPECT_EQ(exit_status_of(std::logic_error("a bug")), 1);
}

TEST(ExitStatus, OfAnExceptionPointer) {
  EXPECT_EQ(exit_status_of(std::exception_ptr{}), 0);
  EXPECT_EQ(exit_status_of(std::make_exception_ptr(config::ConfigError("a.pbtxt", 0, "--resume", "no checkpoint"))), 2);
  EXPECT_EQ(exit_status_of(std::make_exception_ptr(std::runtime_error("a bug"))), 1);
  EXPECT_EQ(exit_status_of(std::make_exception_ptr(42)), 1);  // not a std::exception
}

// run_main's status and what it wrote on std::cerr.
std::pair<int, std::string> run_capturing(const std::function<int()>& body, const ErrorPrefixes& prefixes) {
  std::ostringstream err;
  auto* const saved = std::cerr.rdbuf(err.rdbuf());
  const int status = run_main(body, prefixes);
  std::cerr.rdbuf(saved);
  return {status, err.str()};
}

TEST(RunMain, ReturnsTheBodysStatusAndPrintsNothing) {
  EXPECT_EQ(run_capturing([] { return 0; }, {"error", "internal error"}), std::make_pair(0, std::string()));
  EXPECT_EQ(run_capturing([] { return 7; }, {"error", "internal error"}), std::make_pair(7, std::string()));
}

TEST(RunMain, PrintsTheMessageWithThePrefixOfItsKind) {
  const ErrorPrefixes srlv{"error", "internal error"};
  const auto bad_config = []() -> int { throw config::ConfigError("a.pbtxt", 3, "mission.payload_mass_kg", "is 0"); };
  EXPECT_EQ(run_capturing(bad_config, srlv),
            std::make_pair(2, std::string("error: a.pbtxt:3: mission.payload_mass_kg: is 0\n")));
  EXPECT_EQ(run_capturing([]() -> int { throw InputError("--out x: exists and is not a folder"); }, srlv),
            std::make_pair(2, std::string("error: --out x: exists and is not a folder\n")));
  EXPECT_EQ(run_capturing([]() -> int { throw std::runtime_error("boom"); }, srlv),
            std::make_pair(1, std::string("internal error: boom\n")));
  const ErrorPrefixes coordinator{"error", "srlv-coordinator"};
  EXPECT_EQ(run_capturing([]() -> int { throw std::runtime_error("create_participant failed"); }, coordinator),
            std::make_pair(1, std::string("srlv-coordinator: create_participant failed\n")));
}

}  // namespace
}  // namespace srlv::wire
