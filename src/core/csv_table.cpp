#include "foothold/core/csv_table.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

std::string_view trim(std::string_view text) noexcept {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) {
    text.remove_prefix(1);
  }
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) {
    text.remove_suffix(1);
  }
  return text;
}

std::vector<std::string> splitFields(std::string_view line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    fields.emplace_back(trim(line.substr(start, end - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

}  // namespace

std::optional<std::size_t> CsvTable::findColumn(std::string_view name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) return std::nullopt;
  return static_cast<std::size_t>(it - header.begin());
}

std::size_t CsvTable::requireColumn(std::string_view name) const {
  if (const auto column = findColumn(name)) return *column;
  std::string present;
  for (const auto& h : header)
    present += (present.empty() ? "" : ",") + h;
  throw InputError(source + ": missing column '" + std::string(name) + "' (header: " + present +
                   ")");
}

double CsvTable::number(std::size_t row, std::size_t column) const {
  const std::string& field = rows.at(row).at(column);
  if (const auto value = parseNumber(field)) return *value;
  throw InputError(where(row) + ": column '" + header.at(column) + "': '" + field +
                   "' is not a number");
}

std::string CsvTable::where(std::size_t row) const {
  return source + ":" + std::to_string(line_numbers.at(row));
}

CsvTable parseCsvTable(std::string_view text, std::string source) {
  CsvTable table;
  table.source = std::move(source);
  // A UTF-8 byte order mark (spreadsheet exports) is not part of the first name.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);

  bool have_header = false;
  int line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t newline = text.find('\n', start);
    const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (trim(line).empty()) continue;

    std::vector<std::string> fields = splitFields(line);
    const std::string where = table.source + ":" + std::to_string(line_number);
    if (!have_header) {
      for (std::size_t c = 0; c < fields.size(); ++c) {
        if (fields[c].empty()) {
          throw InputError(where + ": header column " + std::to_string(c + 1) + " has no name");
        }
        if (std::find(fields.begin(), fields.begin() + static_cast<std::ptrdiff_t>(c), fields[c]) !=
            fields.begin() + static_cast<std::ptrdiff_t>(c)) {
          throw InputError(where + ": header names column '" + fields[c] + "' twice");
        }
      }
      table.header = std::move(fields);
      have_header = true;
      continue;
    }
    if (fields.size() != table.header.size()) {
      throw InputError(where + ": " + std::to_string(fields.size()) +
                       " fields, but the header has " + std::to_string(table.header.size()) +
                       " columns");
    }
    table.rows.push_back(std::move(fields));
    table.line_numbers.push_back(line_number);
  }
  if (!have_header) throw InputError(table.source + ": empty file (expected a CSV header line)");
  return table;
}

CsvTable readCsvTable(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path.string() + ": cannot open file for reading");
  std::ostringstream content;
  content << file.rdbuf();
  if (file.bad()) throw InputError(path.string() + ": read error");
  return parseCsvTable(content.str(), path.string());
}

std::optional<double> parseNumber(std::string_view field) noexcept {
  field = trim(field);
  // from_chars rejects a leading '+', which spreadsheets sometimes write.
  if (field.size() > 1 && field.front() == '+' && field[1] != '-') field.remove_prefix(1);
  if (field.empty()) return std::nullopt;
  double value = 0.0;
  const char* first = field.data();
  const char* last = field.data() + field.size();
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc{} || end != last) return std::nullopt;
  return value;
}

void appendNumber(std::string& text, double value) {
  if (std::isnan(value)) {
    text += "nan";
    return;
  }
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (error != std::errc{}) {  // cannot happen with 64 characters
    text += "nan";
    return;
  }
  text.append(buffer, end);
}

std::string formatNumber(double value) {
  std::string text;
  appendNumber(text, value);
  return text;
}

std::string formatRounded(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

void writeCsvTable(const CsvTable& table, const std::filesystem::path& path) {
  writeFileAtomically(path, [&](std::ostream& out) {
    for (std::size_t c = 0; c < table.header.size(); ++c) {
      out << (c ? "," : "") << table.header[c];
    }
    out << '\n';
    for (const auto& row : table.rows) {
      for (std::size_t c = 0; c < row.size(); ++c)
        out << (c ? "," : "") << row[c];
      out << '\n';
    }
  });
}

}  // namespace foothold
