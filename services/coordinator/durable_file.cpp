#include "durable_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/wire_format_lite.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "srlv/core/error.hpp"

namespace srlv::coordinator {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(const std::string& what, const fs::path& path, int error) {
  throw std::runtime_error(fmt::format("cannot {} {}: {}", what, path.string(), std::strerror(error)));
}

void write_all(int fd, std::string_view bytes, const fs::path& path) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("write", path, errno);
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail("open the directory", dir, errno);
  const int rc = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (rc != 0) fail("fsync the directory", dir, error);
}

constexpr int kGenerationsField = 4;  // ResultArchive.generations (idl/srlv/checkpoint.proto)

}  // namespace

void write_file_durably(const fs::path& path, std::string_view bytes) {
  const fs::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("create", tmp, errno);
  try {
    write_all(fd, bytes, tmp);
    if (::fsync(fd) != 0) fail("fsync", tmp, errno);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());  // the previous file is untouched
    throw;
  }
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail("close", tmp, error);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail("rename to", path, error);
  }
  sync_directory(path.parent_path());
}

void sync_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail("open", path, errno);
  const int rc = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (rc != 0) fail("fsync", path, error);
}

void check_resume_prefix(const fs::path& path, std::uint64_t bytes, std::uint64_t lines) {
  const auto refuse = [&](const std::string& why) { throw InputError(path.string() + ":0: --resume: " + why); };
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    refuse(fmt::format("cannot read it ({}): the folder does not match its checkpoint", std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) refuse("not a regular file");
  if (static_cast<std::uint64_t>(st.st_size) < bytes)
    refuse(
        fmt::format("{} bytes, the checkpoint counts {}: the folder does not match its checkpoint", st.st_size, bytes));
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) refuse(fmt::format("cannot open it: {}", std::strerror(errno)));
  std::uint64_t seen = 0, newlines = 0;
  char last = '\n';
  char buffer[65536];
  while (seen < bytes) {
    const ssize_t n =
        ::read(fd, buffer, static_cast<std::size_t>(std::min<std::uint64_t>(sizeof buffer, bytes - seen)));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    for (ssize_t i = 0; i < n; ++i) {
      newlines += buffer[i] == '\n';
      if (buffer[i] == '\0') {
        ::close(fd);
        refuse("holds NUL bytes: the folder does not match its checkpoint");
      }
    }
    last = buffer[n - 1];
    seen += static_cast<std::uint64_t>(n);
  }
  ::close(fd);
  if (seen != bytes || last != '\n' || newlines != lines)
    refuse(fmt::format(
        "its first {} bytes hold {} lines, the checkpoint's generations {}: the folder does not match its checkpoint",
        bytes, newlines, lines));
}

ResultJournal::ResultJournal(const fs::path& dir, bool resume, long checkpointed_generation)
    : path_(dir / "results.journal") {
  std::uint64_t keep = 0;  // bytes of the records of generations 1..checkpointed_generation
  if (resume) {
    const auto refuse = [&](const std::string& why) { throw InputError(path_.string() + ":0: --resume: " + why); };
    std::string bytes;
    {
      const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd < 0)
        refuse(fmt::format("cannot read it ({}): the folder does not match its checkpoint", std::strerror(errno)));
      char buffer[65536];
      ssize_t n;
      while ((n = ::read(fd, buffer, sizeof buffer)) > 0) bytes.append(buffer, static_cast<std::size_t>(n));
      ::close(fd);
    }
    google::protobuf::io::CodedInputStream in(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                              static_cast<int>(bytes.size()));
    long expected = 1;
    while (expected <= checkpointed_generation) {
      std::uint32_t length = 0;
      checkpoint::GenerationRecord record;
      const auto limit_start = in.CurrentPosition();
      if (in.ReadTag() !=
              google::protobuf::internal::WireFormatLite::MakeTag(
                  kGenerationsField, google::protobuf::internal::WireFormatLite::WIRETYPE_LENGTH_DELIMITED) ||
          !in.ReadVarint32(&length))
        refuse(fmt::format("holds {} generations, the checkpoint {}", expected - 1, checkpointed_generation));
      const auto limit = in.PushLimit(static_cast<int>(length));
      if (!record.ParseFromCodedStream(&in) || !in.ConsumedEntireMessage() || record.generation() != expected)
        refuse(fmt::format("a damaged record at byte {}: the folder does not match its checkpoint", limit_start));
      in.PopLimit(limit);
      ++expected;
    }
    keep = static_cast<std::uint64_t>(in.CurrentPosition());
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (resume ? 0 : O_TRUNC), 0644);
  if (fd_ < 0) fail("create", path_, errno);
  if (::ftruncate(fd_, static_cast<off_t>(keep)) != 0 || ::lseek(fd_, static_cast<off_t>(keep), SEEK_SET) < 0)
    fail("truncate", path_, errno);
}

ResultJournal::~ResultJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultJournal::append(const checkpoint::GenerationRecord& record) {
  std::string bytes;
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    google::protobuf::io::CodedOutputStream out(&stream);
    out.WriteTag(google::protobuf::internal::WireFormatLite::MakeTag(
        kGenerationsField, google::protobuf::internal::WireFormatLite::WIRETYPE_LENGTH_DELIMITED));
    out.WriteVarint32(static_cast<std::uint32_t>(record.ByteSizeLong()));
    if (!record.SerializeToCodedStream(&out)) fail("serialise a record for", path_, EINVAL);
  }
  write_all(fd_, bytes, path_);
  if (::fdatasync(fd_) != 0) fail("fsync", path_, errno);
}

void ResultJournal::write_archive(const checkpoint::ResultArchive& header, const fs::path& path) const {
  std::string bytes = header.SerializeAsString();  // a message followed by more of its fields is one message
  const int fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail("read", path_, errno);
  char buffer[65536];
  ssize_t n;
  while ((n = ::read(fd, buffer, sizeof buffer)) > 0) bytes.append(buffer, static_cast<std::size_t>(n));
  const int error = errno;
  ::close(fd);
  if (n < 0) fail("read", path_, error);
  write_file_durably(path, bytes);
}

}  // namespace srlv::coordinator
