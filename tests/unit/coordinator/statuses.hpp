#pragma once
// The status heartbeat an evaluator of the tests' campaign announces itself with.
#include <string>

#include "bus.hpp"

namespace srlv::coordinator::testing {

inline const std::string kCampaign = "unit";

inline wire::StatusMessage status(const std::string& id, wire::Sender sender, std::uint32_t capacity = 1,
                                  bool alive = true) {
  return {.evaluator = id,
          .host = "host",
          .pid = 1,
          .capacity = capacity,
          .load = 0,
          .model_version = wire::model_version(),
          .campaign = kCampaign,
          .alive = alive,
          .sender = sender};
}

}  // namespace srlv::coordinator::testing
