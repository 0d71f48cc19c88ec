#pragma once
// The one way this library turns a failed Cyclone DDS call into an exception.

#include <dds/dds.h>

#include <stdexcept>
#include <string>

namespace srlv::wire {

// `e`, or std::runtime_error naming the failed call and DDS's reason when it is an error code.
inline dds_entity_t check(dds_entity_t e, const char* what) {
  if (e < 0) throw std::runtime_error(std::string("DDS: ") + what + " failed: " + dds_strretcode(e));
  return e;
}

}  // namespace srlv::wire
