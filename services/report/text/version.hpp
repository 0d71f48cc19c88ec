#pragma once
// The version of this build, as `srlv --version` prints it and every results folder keeps it
// (version.txt): the project version and the git commit of the configured tree.

#include <filesystem>
#include <string>

namespace srlv::report {

std::string version_text();  // "srlv 0.1.0 (git 0123456789ab)"

// DIR/version.txt: version_text() and a newline, the build that (last) wrote the results folder DIR
// (simulate --out, sweep, sensitivity, montecarlo, study; a campaign's folder writes its own, durably).
// Throws std::runtime_error when it cannot be written.
void write_version_file(const std::filesystem::path& dir);

}  // namespace srlv::report
