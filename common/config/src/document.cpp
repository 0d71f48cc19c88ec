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

// Range checks of the blocks that bound a campaign's work and time (optimizer, reuse_optimizer,
// service): a value outside its range would hang, exhaust memory or crash a campaign, so it is a
// config error at load time. NaN fails every check (comparisons with NaN are false).
void check_range(const Document& doc, std::string_view block, std::string_view field, double value, double lo, double hi,
                 bool lo_open = false) {
  const bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!ok) doc.fail({{block}, {field}}, fmt::format("{} is out of range: must be in {}{:g}, {:g}]", value, lo_open ? "(" : "[", lo, hi));
}

void check_campaign_blocks(const Document& doc) {
  const auto& c = doc.config();
  if (c.has_optimizer()) {
    const auto& o = c.optimizer();
    const auto range = [&](std::string_view f, bool has, double v, double lo, double hi, bool lo_open = false) {
      if (has) check_range(doc, "optimizer", f, v, lo, hi, lo_open);
    };
    range("islands", o.has_islands(), o.islands(), 1, 256);
    range("population", o.has_population(), o.population(), 5, 10000);
    range("generations", o.has_generations(), o.generations(), 1, 10'000'000);
    range("migration_interval", o.has_migration_interval(), o.migration_interval(), 1, 10'000'000);
    range("F", o.has_f(), o.f(), 0, 2, true);
    range("CR", o.has_cr(), o.cr(), 0, 1);
    range("max_evaluations", o.has_max_evaluations(), static_cast<double>(o.max_evaluations()), 0, 1e12);
    range("stagnation_generations", o.has_stagnation_generations(), o.stagnation_generations(), 0, 10'000'000);
    range("target_fitness", o.has_target_fitness(), o.target_fitness(), -1e15, 1e15);
    range("max_lh2_expansion_ratio", o.has_max_lh2_expansion_ratio(), o.max_lh2_expansion_ratio(), 1, 1e6);
    const double members = static_cast<double>(o.has_islands() ? o.islands() : 4) * (o.has_population() ? o.population() : 20);
    if (members > 1e6) doc.fail({{"optimizer"}, {"population"}}, fmt::format("islands x population is {:g}: at most 1000000", members));
  }
  if (c.has_reuse_optimizer()) {
    const auto& r = c.reuse_optimizer();
    const auto range = [&](std::string_view f, bool has, double v, double lo, double hi, bool lo_open = false) {
      if (has) check_range(doc, "reuse_optimizer", f, v, lo, hi, lo_open);
    };
    range("memory_size", r.has_memory_size(), r.memory_size(), 2, 100000);
    range("improvisations", r.has_improvisations(), static_cast<double>(r.improvisations()), 1, 1e8);
    range("batch", r.has_batch(), r.batch(), 1, 100000);
    range("hmcr", r.has_hmcr(), r.hmcr(), 0, 1);
    range("par_min", r.has_par_min(), r.par_min(), 0, 1);
    range("par_max", r.has_par_max(), r.par_max(), 0, 1);
    range("bw_min", r.has_bw_min(), r.bw_min(), 0, 1e6, true);
    range("bw_max", r.has_bw_max(), r.bw_max(), 0, 1e6, true);
    if (r.has_par_min() && r.has_par_max() && r.par_min() > r.par_max())
      doc.fail({{"reuse_optimizer"}, {"par_min"}}, fmt::format("{} is above par_max {}", r.par_min(), r.par_max()));
    if (r.has_bw_min() && r.has_bw_max() && r.bw_min() > r.bw_max())
      doc.fail({{"reuse_optimizer"}, {"bw_min"}}, fmt::format("{} is above bw_max {}", r.bw_min(), r.bw_max()));
  }
  if (c.has_service()) {
    const auto& s = c.service();
    if (s.has_result_deadline_s()) check_range(doc, "service", "result_deadline_s", s.result_deadline_s(), 0.01, 86400);
    if (s.has_evaluator_wait_s()) check_range(doc, "service", "evaluator_wait_s", s.evaluator_wait_s(), 0.1, 7 * 86400.0);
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
    : std::runtime_error(fmt::format("{}:{}: {}: {}", file, line, field.empty() ? "config" : field, message)),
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
    throw ConfigError(doc->file_name_, errors.line_0 + 1, quoted_field(errors.text),
                      errors.text.empty() ? "cannot parse the config" : errors.text);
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
