#include "arena/format/csv.hpp"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "arena/core/error.hpp"

namespace arena {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

// Splits one line into cells; quoted cells keep their content verbatim ("" is a literal quote).
std::vector<std::string> splitLine(const std::string& line, const std::string& where) {
  std::vector<std::string> cells;
  std::string cell;
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (true) {
    // Skip leading blanks of the cell.
    while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
    cell.clear();
    if (i < n && line[i] == '"') {
      const std::size_t open_column = i + 1;
      ++i;
      bool closed = false;
      while (i < n) {
        if (line[i] == '"') {
          if (i + 1 < n && line[i + 1] == '"') {
            cell += '"';
            i += 2;
          } else {
            closed = true;
            ++i;
            break;
          }
        } else {
          cell += line[i++];
        }
      }
      if (!closed)
        throw InvalidInput(where + ":" + std::to_string(open_column) + ": unterminated quoted cell");
      while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i < n && line[i] != ',')
        throw InvalidInput(where + ":" + std::to_string(i + 1) + ": unexpected text after a quoted cell");
      cells.push_back(cell);
    } else {
      const std::size_t start = i;
      while (i < n && line[i] != ',') {
        if (line[i] == '"')
          throw InvalidInput(where + ":" + std::to_string(i + 1) + ": stray quote inside an unquoted cell");
        ++i;
      }
      cells.push_back(trim(line.substr(start, i - start)));
    }
    if (i >= n) break;
    ++i;  // the comma
  }
  return cells;
}

bool isBlankOrComment(const std::string& line) {
  const auto first = line.find_first_not_of(" \t");
  return first == std::string::npos || line[first] == '#';
}

}  // namespace

CsvTable CsvTable::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(path + ": cannot open the file for reading (" + std::strerror(errno) + ")");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InvalidInput(path + ": read error");
  return parse(buffer.str(), path);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& source_name) {
  CsvTable table;
  table.source_ = source_name;
  std::size_t line_number = 0;
  std::size_t pos = 0;
  bool have_header = false;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find('\0') != std::string::npos)
      throw InvalidInput(source_name + ":" + std::to_string(line_number) + ": binary data (NUL byte), not CSV");
    if (isBlankOrComment(line)) continue;
    const std::string where = source_name + ":" + std::to_string(line_number);
    std::vector<std::string> cells = splitLine(line, where);
    if (!have_header) {
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (cells[c].empty())
          throw InvalidInput(where + ":" + std::to_string(c + 1) + ": empty column name in the header");
        if (!table.column_index_.emplace(cells[c], c).second)
          throw InvalidInput(where + ":" + std::to_string(c + 1) + ": duplicate column name \"" + cells[c] +
                             "\" in the header");
      }
      table.header_ = std::move(cells);
      table.header_line_ = line_number;
      have_header = true;
      continue;
    }
    if (cells.size() != table.header_.size())
      throw InvalidInput(where + ": " + std::to_string(cells.size()) + " cells, but the header (line " +
                         std::to_string(table.header_line_) + ") has " + std::to_string(table.header_.size()) +
                         " columns");
    table.rows_.push_back(std::move(cells));
    table.lines_.push_back(line_number);
  }
  if (!have_header) throw InvalidInput(source_name + ": empty file, expected a CSV header row");
  return table;
}

void CsvTable::requireColumns(const std::vector<std::string>& names) const {
  std::string missing;
  for (const auto& name : names) {
    if (hasColumn(name)) continue;
    if (!missing.empty()) missing += ", ";
    missing += "\"" + name + "\"";
  }
  if (missing.empty()) return;
  std::string present;
  for (const auto& name : header_) present += (present.empty() ? "" : ", ") + name;
  throw InvalidInput(source_ + ":" + std::to_string(header_line_) + ": missing column(s) " + missing +
                     " (the header has: " + present + ")");
}

std::size_t CsvTable::columnNumber(const std::string& column) const {
  const auto it = column_index_.find(column);
  if (it == column_index_.end()) requireColumns({column});
  return it->second + 1;
}

const std::string& CsvTable::text(std::size_t row, const std::string& column) const {
  return rows_.at(row).at(columnNumber(column) - 1);
}

double CsvTable::number(std::size_t row, const std::string& column) const {
  const std::string& cell = text(row, column);
  if (cell.empty()) throw InvalidInput(where(row, column) + ": empty cell, expected a number");
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  if (*first == '+') ++first;
  double value = 0.0;
  const auto result = std::from_chars(first, last, value);
  if (result.ec == std::errc::result_out_of_range)
    throw InvalidInput(where(row, column) + ": \"" + cell + "\" is out of the range of a double");
  if (result.ec != std::errc() || result.ptr != last)
    throw InvalidInput(where(row, column) + ": \"" + cell + "\" is not a number");
  if (!std::isfinite(value))
    throw InvalidInput(where(row, column) + ": \"" + cell + "\" is not a finite number");
  return value;
}

std::string CsvTable::where(std::size_t row, const std::string& column) const {
  return source_ + ":" + std::to_string(lineOf(row)) + ":" + std::to_string(columnNumber(column)) +
         " (column \"" + column + "\")";
}

std::string CsvTable::where(std::size_t row) const { return source_ + ":" + std::to_string(lineOf(row)); }

std::string formatNumber(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

void writeTextFileAtomically(const std::string& path, const std::string& text) {
  require(!path.empty(), "output path", path, "must not be empty");
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InvalidInput(path + ": cannot open for writing (" + std::strerror(errno) + ")");
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::remove(temporary.c_str());
      throw InvalidInput(path + ": write error");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw InvalidInput(path + ": cannot move the written file into place (" + reason + ")");
  }
}

}  // namespace arena
