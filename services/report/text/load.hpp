#pragma once
// Reading a config file: the one place where the front end touches the file system for input.

#include <memory>
#include <string>

#include "srlv/config/document.hpp"

namespace srlv::report {

// Reads and parses FILE; throws ConfigError (exit status 2) when it cannot be read or parsed.
std::unique_ptr<config::Document> load_config(const std::string& path);

}  // namespace srlv::report
