#include "version.hpp"

#include <fstream>
#include <stdexcept>

namespace srlv::report {

void write_version_file(const std::filesystem::path& dir) {
  const auto path = dir / "version.txt";
  std::ofstream out(path, std::ios::trunc);
  out << version_text() << '\n';
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace srlv::report
