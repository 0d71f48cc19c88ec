#include "load.hpp"

namespace srlv::report {

std::unique_ptr<config::Document> load_config(const std::string& path) {
  return config::Document::parse(config::read_config_file(path), path);  // bounded: a regular file of at most 16 MB
}

}  // namespace srlv::report
