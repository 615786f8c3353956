#pragma once
/// @file A small strict CSV reader (header row, named columns) and an atomic text-file writer.
///
/// Format accepted by CsvTable:
/// - the first non-comment line is the header: comma-separated column names, unique, non-empty;
/// - every following line is one row with exactly as many cells as the header;
/// - cells are trimmed of surrounding spaces and tabs; a cell may be double-quoted ("a, b"; "" is a quote);
///   a quoted cell cannot span lines;
/// - lines whose first non-blank character is '#' are comments; blank lines are skipped; CRLF is accepted.
/// Every error is an arena::InvalidInput whose message starts with "<file>:<line>" (and ":<column>"
/// when one cell is at fault), compiler style, so that it fits on one line and editors can jump to it.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace arena {

class CsvTable {
 public:
  /// Reads and parses `path`. Throws InvalidInput if the file cannot be read, is empty (no header),
  /// or is malformed.
  static CsvTable read(const std::string& path);
  /// Parses `text`; `source_name` (usually the file name) prefixes every error message.
  static CsvTable parse(const std::string& text, const std::string& source_name);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& header() const { return header_; }
  /// The 1-based line of the header row.
  std::size_t headerLine() const { return header_line_; }
  std::size_t rowCount() const { return rows_.size(); }
  bool hasColumn(const std::string& name) const { return column_index_.count(name) != 0; }

  /// Throws InvalidInput naming every column of `names` that the header lacks (and the file, line 1 of
  /// the header). Columns not asked for are ignored by the whole API.
  void requireColumns(const std::vector<std::string>& names) const;

  /// The cell of `row` (0-based data row) in `column`, as text. Throws if the column does not exist.
  const std::string& text(std::size_t row, const std::string& column) const;
  /// The cell parsed strictly as a finite number (the whole cell must be a number: no "12abc", no empty
  /// cell, no nan/inf). The error names file, line, column number and column name, and the bad cell.
  double number(std::size_t row, const std::string& column) const;

  /// The 1-based line of the file that holds data row `row`.
  std::size_t lineOf(std::size_t row) const { return lines_.at(row); }
  /// The 1-based column number of `column` in the header.
  std::size_t columnNumber(const std::string& column) const;
  /// "<file>:<line>:<column> (column "<name>")", the prefix of an error about one cell.
  std::string where(std::size_t row, const std::string& column) const;
  /// "<file>:<line>", the prefix of an error about a whole row.
  std::string where(std::size_t row) const;

 private:
  std::string source_;
  std::vector<std::string> header_;
  std::size_t header_line_ = 0;
  std::map<std::string, std::size_t> column_index_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<std::size_t> lines_;
};

/// Formats a double for CSV/YAML output: the shortest text that reads back to the same double.
std::string formatNumber(double value);

/// Writes `text` to `path` through a temporary file in the same directory and a rename, so that on any
/// failure no partial file is left at `path` (an existing file there stays untouched until the rename).
/// Throws InvalidInput naming the path if the file cannot be written.
void writeTextFileAtomically(const std::string& path, const std::string& text);

}  // namespace arena
