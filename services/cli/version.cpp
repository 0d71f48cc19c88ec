#include "version.hpp"

namespace srlv::cli {

std::string version_text() { return std::string("srlv ") + SRLV_VERSION + " (git " + SRLV_GIT_COMMIT + ")"; }

}  // namespace srlv::cli
