#pragma once
// The campaign's state and records as their Protobuf messages (idl/srlv/checkpoint.proto): the
// archipelago of the first loop <-> checkpoint.pb, a generation's populations -> results.journal.

#include <cstdint>
#include <filesystem>
#include <string_view>

#include "srlv/checkpoint.pb.h"
#include "srlv/optimization/archipelago.hpp"

namespace srlv::coordinator {

checkpoint::Member member_message(const optim::Member& m);
optim::Member member_of(const checkpoint::Member& m);

// What a resume needs beside the archipelago: the config it belongs to (kept as its identity and
// SHA-256, config_identity.hpp), the seed, how much of generations.csv it counts, the wall time so far.
struct CheckpointHeader {
  std::string_view config_text;
  std::uint64_t seed = 0, csv_bytes = 0;
  double elapsed_s = 0;
};

checkpoint::Checkpoint checkpoint_message(const optim::Archipelago& archipelago, const CheckpointHeader& header);
optim::Archipelago::State state_of(const checkpoint::Checkpoint& c);

// DIR/checkpoint.pb, durably: a kill or a full disk at any moment leaves the last complete checkpoint.
void write_checkpoint(const std::filesystem::path& dir, const optim::Archipelago& archipelago,
                      const CheckpointHeader& header);

// The generation's populations, for the result journal.
checkpoint::GenerationRecord generation_record(const optim::Archipelago& archipelago);

}  // namespace srlv::coordinator
