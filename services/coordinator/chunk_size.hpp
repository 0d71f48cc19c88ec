#pragma once
// How many candidates a chunk of a batch carries, and how many chunks an evaluator thread may hold.
//
// Several candidates per sample, so that the cost of a sample (tens of microseconds each way on
// loopback, notes/dds.md) stays small against the work it carries; and, while plenty waits, a second
// chunk in flight per evaluator thread, so that a thread that finishes finds its next chunk waiting
// instead of a round trip (none at a batch's tail, where it would wait behind the first while another
// evaluator idles).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace srlv::coordinator {

inline constexpr std::uint32_t kChunksPerThread = 2;
inline constexpr double kChunkWork_s = 0.01;         // a chunk carries this much work, by the evaluations' mean time
inline constexpr double kLeastChunkWork_s = 0.0002;  // and at least this much at the end of a batch
inline constexpr std::size_t kMaxChunk = 512;        // candidates per chunk at most

// As many candidates as kChunkWork_s of work by the evaluations' mean time so far (0: none yet, one
// candidate): one per chunk for evaluations of milliseconds (the work spreads over every thread),
// many for short ones (a batch of microsecond evaluations is not worth a round trip to each of many
// evaluators). Guided towards the end of a batch: no larger than a share of the `waiting` candidates
// (kChunksPerThread chunks for each of the live evaluators' `threads`), so the evaluators finish
// together, though never below kLeastChunkWork_s of work; always 1 to kMaxChunk.
inline std::size_t chunk_size(double mean_evaluation_s, std::size_t waiting, std::size_t threads) {
  if (mean_evaluation_s <= 0) return 1;
  const double by_time = std::ceil(kChunkWork_s / mean_evaluation_s);
  const double least = std::ceil(kLeastChunkWork_s / mean_evaluation_s);
  const double share = std::ceil(static_cast<double>(waiting) / static_cast<double>(kChunksPerThread * threads));
  return static_cast<std::size_t>(
      std::clamp(std::min(by_time, std::max(share, least)), 1.0, static_cast<double>(kMaxChunk)));
}

// The chunks an evaluator thread may hold at once: kChunksPerThread (the prefetch) while more waits
// than one chunk of `size` for each of the `threads`, one at the batch's tail.
inline std::uint32_t chunks_per_thread(std::size_t waiting, std::size_t threads, std::size_t size) {
  return waiting > threads * size ? kChunksPerThread : 1;
}

}  // namespace srlv::coordinator
