#include "srlv/core/csv.hpp"

#include <fmt/format.h>

#include <charconv>

#include "srlv/core/error.hpp"

namespace srlv {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> split(std::string_view line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.emplace_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

CsvTable::CsvTable(std::string_view text, std::string name) : name_(std::move(name)) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    auto end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const auto line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    if (line.empty()) continue;
    if (line.front() == '#') {
      const auto body = line.substr(1);
      const auto colon = body.find(':');
      if (colon == std::string_view::npos) continue;
      auto value = body.substr(colon + 1);
      value = trim(value.substr(0, value.find('#')));
      meta_.emplace(std::string(trim(body.substr(0, colon))), std::string(value));
      continue;
    }
    if (header_.empty()) {
      header_ = split(line);
      continue;
    }
    auto row = split(line);
    if (row.size() != header_.size())
      throw InputError(fmt::format("{}: row {} has {} cells, the header has {}", name_, cells_.size() + 1, row.size(),
                                   header_.size()));
    cells_.push_back(std::move(row));
  }
  if (header_.empty()) throw InputError(fmt::format("{}: no header line", name_));
}

std::size_t CsvTable::column_index(std::string_view column) const {
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == column) return i;
  throw InputError(fmt::format("{}: no column '{}'", name_, column));
}

bool CsvTable::has_column(std::string_view column) const {
  for (const auto& h : header_)
    if (h == column) return true;
  return false;
}

const std::string& CsvTable::cell(std::size_t row, std::string_view column) const {
  return cells_.at(row).at(column_index(column));
}

bool CsvTable::has_number(std::size_t row, std::string_view column) const { return !cell(row, column).empty(); }

double CsvTable::number(std::size_t row, std::string_view column) const {
  const auto& text = cell(row, column);
  double value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
    throw InputError(fmt::format("{}: row {}, column '{}': '{}' is not a number", name_, row + 1, column, text));
  return value;
}

bool CsvTable::has_meta(std::string_view key) const { return meta_.find(key) != meta_.end(); }

const std::string& CsvTable::meta(std::string_view key) const {
  const auto it = meta_.find(key);
  if (it == meta_.end()) throw InputError(fmt::format("{}: no '# {}:' line", name_, key));
  return it->second;
}

double CsvTable::meta_number(std::string_view key) const {
  const auto& text = meta(key);
  double value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size())
    throw InputError(fmt::format("{}: '# {}: {}' is not a number", name_, key, text));
  return value;
}

}  // namespace srlv
