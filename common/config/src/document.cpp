#include "srlv/config/document.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <google/protobuf/io/tokenizer.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "srlv/config/ranges.hpp"

namespace srlv::config {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::TextFormat;

// Keeps the first error protobuf reports while parsing.
class FirstError : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, google::protobuf::io::ColumnNumber column, const std::string& message) override {
    if (!has_error) {
      has_error = true;
      line_0 = line;
      column_0 = column;
      text = message;
    }
  }
  void AddWarning(int, google::protobuf::io::ColumnNumber, const std::string&) override {}
  bool has_error = false;
  int line_0 = 0, column_0 = 0;
  std::string text;
};

// The field name protobuf's message quotes ("... has no field named \"x\"."), if any.
std::string quoted_field(const std::string& message) {
  const auto last = message.rfind('"');
  if (last == std::string::npos || last == 0) return {};
  const auto first = message.rfind('"', last - 1);
  if (first == std::string::npos) return {};
  return message.substr(first + 1, last - first - 1);
}

// The 0-based line to report for a parse error at (line_0, column_0). protobuf reports an unknown
// enum value once it has read the token after it, which is often on the next line: the line of the
// value itself is the one to name.
int error_line(std::string_view text, int line_0, int column_0, const std::string& message) {
  static constexpr std::string_view kUnknownEnum = "Unknown enumeration value of \"";
  if (!message.starts_with(kUnknownEnum)) return line_0;
  const auto end = message.find('"', kUnknownEnum.size());
  if (end == std::string::npos) return line_0;
  const std::string value = message.substr(kUnknownEnum.size(), end - kUnknownEnum.size());
  std::size_t offset = 0;
  for (int line = 0; line < line_0 && offset < text.size(); ++line) {
    offset = text.find('\n', offset);
    offset = offset == std::string_view::npos ? text.size() : offset + 1;
  }
  offset = std::min(text.size(), offset + static_cast<std::size_t>(std::max(column_0, 0)));
  const auto at = text.rfind(value, offset);
  if (at == std::string_view::npos || value.empty()) return line_0;
  return static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// The checks of the campaign blocks that involve several fields (each field's own range is in the
// range table, ranges.cpp): a campaign's members, the harmony search's parameter pairs.
void check_campaign_blocks(const Document& doc) {
  const auto& c = doc.config();
  if (c.has_optimizer()) {
    const auto& o = c.optimizer();
    const double members =
        static_cast<double>(o.has_islands() ? o.islands() : 4) * (o.has_population() ? o.population() : 20);
    if (members > 1e6)
      doc.fail({{"optimizer"}, {"population"}}, fmt::format("islands x population is {:g}: at most 1000000", members));
  }
  if (c.has_reuse_optimizer()) {
    const auto& r = c.reuse_optimizer();
    if (r.has_par_min() && r.has_par_max() && r.par_min() > r.par_max())
      doc.fail({{"reuse_optimizer"}, {"par_min"}}, fmt::format("{} is above par_max {}", r.par_min(), r.par_max()));
    if (r.has_bw_min() && r.has_bw_max() && r.bw_min() > r.bw_max())
      doc.fail({{"reuse_optimizer"}, {"bw_min"}}, fmt::format("{} is above bw_max {}", r.bw_min(), r.bw_max()));
  }
}

}  // namespace

std::string read_config_file(const std::string& path, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO without a writer must not block; a non-regular file is refused.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw ConfigError(path, 0, "", fmt::format("cannot open the file: {}", std::strerror(errno)));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw ConfigError(path, 0, "", "not a regular file (a device, FIFO or directory is not a config)");
  }
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    ::close(fd);
    throw ConfigError(path, 0, "", fmt::format("{} bytes: a config is at most {} bytes", st.st_size, max_bytes));
  }
  std::string text;
  char buffer[65536];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      throw ConfigError(path, 0, "", fmt::format("cannot read the file: {}", std::strerror(error)));
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) {  // it grew while read
      ::close(fd);
      throw ConfigError(path, 0, "", fmt::format("more than {} bytes: a config is at most that", max_bytes));
    }
  }
  ::close(fd);
  return text;
}

ConfigError::ConfigError(const std::string& file, int line, const std::string& field, const std::string& message)
    : InputError(fmt::format("{}:{}: {}: {}", file, line, field.empty() ? "config" : field, message)),
      file_(file),
      line_(line),
      field_(field) {}

std::string to_string(const FieldPath& path) {
  std::string out;
  for (const auto& step : path) {
    if (!out.empty()) out += '.';
    out += step.field;
    if (step.index >= 0) out += fmt::format("[{}]", step.index + 1);  // 1-based for people
  }
  return out;
}

std::unique_ptr<Document> Document::parse(std::string_view text, std::string file_name) {
  std::unique_ptr<Document> doc(new Document());
  doc->file_name_ = std::move(file_name);
  FirstError errors;
  TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  parser.WriteLocationsTo(&doc->locations_);
  const bool ok = parser.ParseFromString(std::string(text), &doc->config_);
  if (!ok || errors.has_error)
    throw ConfigError(doc->file_name_, error_line(text, errors.line_0, errors.column_0, errors.text) + 1,
                      quoted_field(errors.text), errors.text.empty() ? "cannot parse the config" : errors.text);
  check_ranges(*doc);
  check_campaign_blocks(*doc);
  return doc;
}

std::unique_ptr<Document> Document::from_config(Config config, std::string name) {
  std::unique_ptr<Document> doc(new Document());
  doc->config_ = std::move(config);
  doc->file_name_ = std::move(name);
  return doc;
}

int Document::line_of(const FieldPath& path) const {
  const Descriptor* type = Config::descriptor();
  const TextFormat::ParseInfoTree* tree = &locations_;
  int line_0 = 0;
  for (const auto& step : path) {
    const FieldDescriptor* field = type ? type->FindFieldByName(std::string(step.field)) : nullptr;
    if (!field || !tree) break;
    // protobuf aborts on an index that does not fit the field: none for a singular field, the first
    // for a repeated one given without an index (a path like {"stage"} names the first stage).
    const int index = field->is_repeated() ? std::max(step.index, 0) : -1;
    const auto location = tree->GetLocation(field, index);
    if (location.line < 0) break;  // not in the file: report the enclosing field
    line_0 = location.line;
    tree = field->message_type() ? tree->GetTreeForNested(field, index) : nullptr;
    type = field->message_type();
  }
  return line_0 + 1;
}

void Document::fail(const FieldPath& path, const std::string& message) const {
  throw ConfigError(file_name_, line_of(path), to_string(path), message);
}

}  // namespace srlv::config
