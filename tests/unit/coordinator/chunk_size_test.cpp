// chunk_size() and chunks_per_thread() against values worked by hand from their rules and constants
// (chunk_size.hpp): kChunkWork_s = 0.01 s of work by the mean, at most a share of what waits
// (kChunksPerThread = 2 chunks per thread), at least kLeastChunkWork_s = 0.0002 s of work, 1 to
// kMaxChunk = 512 candidates. The means are chosen so that no quotient falls on an integer.
#include <gtest/gtest.h>

#include "chunk_size.hpp"

namespace srlv::coordinator {
namespace {

TEST(ChunkSize, OneCandidateUntilAMeanIsKnown) {
  EXPECT_EQ(chunk_size(0, 10000, 1), 1u);
  EXPECT_EQ(chunk_size(-1, 10000, 1), 1u);
}

TEST(ChunkSize, CarriesTheWorkOfTheMean) {
  // 0.01 / 3e-5 = 333.3 -> 334; the share, 100000 / (2 * 1) = 50000, does not bind.
  EXPECT_EQ(chunk_size(3e-5, 100000, 1), 334u);
  // 0.01 / 0.003 = 3.33 -> 4.
  EXPECT_EQ(chunk_size(0.003, 1000, 2), 4u);
}

TEST(ChunkSize, NoLargerThanTheMostCandidates) {
  // 0.01 / 3e-6 = 3333.3 -> 3334, clamped.
  EXPECT_EQ(chunk_size(3e-6, 1000000, 1), kMaxChunk);
  EXPECT_EQ(kMaxChunk, 512u);
}

TEST(ChunkSize, OneCandidateForLongEvaluations) {
  // 0.01 / 0.03 = 0.33 -> 1, however much waits.
  EXPECT_EQ(chunk_size(0.03, 100000, 1), 1u);
  EXPECT_EQ(chunk_size(2.5, 100000, 64), 1u);
}

TEST(ChunkSize, GuidedTowardsTheTailOfABatch) {
  // Mean 3e-5 s on 3 threads: by time 334, least 0.0002 / 3e-5 = 6.67 -> 7; the share is
  // ceil(waiting / 6).
  EXPECT_EQ(chunk_size(3e-5, 3000, 3), 334u);  // share 500
  EXPECT_EQ(chunk_size(3e-5, 1000, 3), 167u);  // share 166.67 -> 167
  EXPECT_EQ(chunk_size(3e-5, 300, 3), 50u);    // share 50
  EXPECT_EQ(chunk_size(3e-5, 40, 3), 7u);      // share 6.67 -> 7, the least
  EXPECT_EQ(chunk_size(3e-5, 10, 3), 7u);      // share 2: the least
  EXPECT_EQ(chunk_size(3e-5, 0, 3), 7u);
}

TEST(ChunkSize, TheLeastWorkNeverAboveTheWorkByTime) {
  // Mean 0.0015 s: by time 6.67 -> 7, least 0.133 -> 1: with little waiting, one candidate.
  EXPECT_EQ(chunk_size(0.0015, 3, 2), 1u);   // share 0.75 -> 1
  EXPECT_EQ(chunk_size(0.0015, 20, 2), 5u);  // share 5
  EXPECT_EQ(chunk_size(0.0015, 60, 2), 7u);  // share 15: the work by time
}

TEST(ChunksPerThread, APrefetchWhilePlentyWaits) {
  EXPECT_EQ(chunks_per_thread(81, 4, 20), kChunksPerThread);
  EXPECT_EQ(kChunksPerThread, 2u);
  EXPECT_EQ(chunks_per_thread(80, 4, 20), 1u);  // one chunk per thread: the tail
  EXPECT_EQ(chunks_per_thread(0, 1, 1), 1u);
}

}  // namespace
}  // namespace srlv::coordinator
