#include "srlv/core/build_info.hpp"

namespace srlv {

std::string version_text() { return std::string("srlv ") + SRLV_VERSION + " (git " + SRLV_GIT_COMMIT + ")"; }

}  // namespace srlv
