#pragma once
// Files of a results folder that must survive a kill, a crash or a full disk at any moment
// (checkpoint.pb, results.pb, the generations and the result journal), and the checks a resume makes
// of the folder before trusting it.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "srlv/checkpoint.pb.h"

namespace srlv::coordinator {

// Writes `bytes` to `path` so that either the previous file or the new one is there, whole: a
// temporary beside it, every write and the close checked, fsync of the file, rename over `path`,
// fsync of the directory. The previous file stays until the new one is durable. Throws
// std::runtime_error naming the path and the system's reason (a full disk: "No space left on device").
void write_file_durably(const std::filesystem::path& path, std::string_view bytes);

// fsync of a file written through another stream (the generations table), and of its directory.
void sync_file(const std::filesystem::path& path);

// --resume: `path` must exist, hold at least `bytes` bytes, and its first `bytes` bytes must be
// exactly `lines` whole lines (the header and a row per member of every checkpointed generation).
// Throws InputError("path:0: --resume: ...") otherwise (exit 2): a crafted byte count
// never resizes the file.
void check_resume_prefix(const std::filesystem::path& path, std::uint64_t bytes, std::uint64_t lines);

// The archive's generation records, appended to DIR/results.journal as the campaign runs (a
// serialized ResultArchive of `generations` fields only, so that results.pb is its header followed
// by the journal). On resume it keeps the records of the checkpointed generations (and refuses,
// exit 2, when some are missing): results.pb always holds the whole campaign, and the records are
// not kept in memory.
class ResultJournal {
 public:
  ResultJournal(const std::filesystem::path& dir, bool resume, long checkpointed_generation);
  ~ResultJournal();
  ResultJournal(const ResultJournal&) = delete;
  ResultJournal& operator=(const ResultJournal&) = delete;

  // Appended and fsynced: call it before the checkpoint that counts this generation.
  void append(const checkpoint::GenerationRecord& record);
  // results.pb: `header` (an archive without generations) then every record, durably.
  void write_archive(const checkpoint::ResultArchive& header, const std::filesystem::path& path) const;

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace srlv::coordinator
