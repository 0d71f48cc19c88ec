#pragma once
// version.txt: the build (srlv/core/build_info.hpp) that wrote a results folder.

#include <filesystem>
#include <string>

#include "srlv/core/build_info.hpp"

namespace srlv::report {

// DIR/version.txt: version_text() and a newline, the build that (last) wrote the results folder DIR
// (simulate --out, sweep, sensitivity, montecarlo, study; a campaign's folder writes its own, durably).
// Throws std::runtime_error when it cannot be written.
void write_version_file(const std::filesystem::path& dir);

}  // namespace srlv::report
