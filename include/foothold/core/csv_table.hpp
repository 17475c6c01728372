// Small CSV tables with a header line: the format of sample and prediction files.
//
// Sample files (sample_set.hpp) and the `predict` command's input and output
// are plain CSV: one header line naming the columns, then one record per
// line. Fields are separated by commas and trimmed of surrounding blanks;
// quoting is not supported (no field of these files needs a comma). Blank
// lines are skipped. Every malformed line raises InputError naming the file
// and the 1-based line number, so a user can find it in an editor.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace foothold {

/// A CSV file held as text fields; numbers are parsed on demand.
struct CsvTable {
  std::string source;                          ///< file name, for messages
  std::vector<std::string> header;             ///< column names
  std::vector<std::vector<std::string>> rows;  ///< each has header.size() fields
  std::vector<int> line_numbers;               ///< 1-based file line of each row

  /// Index of column `name` (exact match), or nullopt.
  [[nodiscard]] std::optional<std::size_t> findColumn(std::string_view name) const;
  /// Index of column `name`; InputError "<source>: missing column 'name'" otherwise.
  [[nodiscard]] std::size_t requireColumn(std::string_view name) const;
  /// Field (row, column) as a number; InputError with file:line and the column
  /// name when it is not a number. "nan" and "inf" parse (check finiteness yourself).
  [[nodiscard]] double number(std::size_t row, std::size_t column) const;
  /// "<source>:<line>" of a row, for messages.
  [[nodiscard]] std::string where(std::size_t row) const;
};

/// Parses CSV text; `source` names it in messages. InputError on an empty
/// text, an empty or repeated column name, or a line whose field count
/// differs from the header's.
[[nodiscard]] CsvTable parseCsvTable(std::string_view text, std::string source);

/// Reads and parses a CSV file; InputError when it cannot be read.
[[nodiscard]] CsvTable readCsvTable(const std::filesystem::path& path);

/// Parses a whole field as a double ("nan", "inf" accepted); nullopt if it is
/// not exactly one number.
[[nodiscard]] std::optional<double> parseNumber(std::string_view field) noexcept;

/// Formats a double so that parseNumber gives back the same bits (shortest
/// round-trip form; "nan", "inf", "-inf" for the non-finite values). Every
/// number foothold writes to a CSV file or shows in a message goes through
/// it, so a user sees exactly the value that was read or used.
[[nodiscard]] std::string formatNumber(double value);

/// formatNumber(value) appended to `text`, without a temporary string (for
/// large tables).
void appendNumber(std::string& text, double value);

/// Six significant digits ("%.6g"): for a message that shows a value the
/// user did not type as such, e.g. a limit read in degrees and checked in
/// radians, where the round trip leaves 29.999999999999996 for 30.
[[nodiscard]] std::string formatRounded(double value);

/// Writes `table` (header + rows) to `path` atomically.
void writeCsvTable(const CsvTable& table, const std::filesystem::path& path);

}  // namespace foothold
