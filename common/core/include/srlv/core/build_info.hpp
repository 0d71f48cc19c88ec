#pragma once
// The version of this build, as every executable's --version prints it and every results folder keeps
// it (version.txt): the project version and the git commit of the configured tree.

#include <string>

namespace srlv {

std::string version_text();  // "srlv 0.1.0 (git 0123456789ab)"

}  // namespace srlv
