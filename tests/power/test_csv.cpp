// The strict CSV reader: header, named columns, one-line errors naming file, line and column.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "arena/core/error.hpp"
#include "arena/format/csv.hpp"

namespace arena {
namespace {

std::string errorOf(const std::string& text, const std::string& column = "", std::size_t row = 0) {
  try {
    const CsvTable table = CsvTable::parse(text, "f.csv");
    if (!column.empty()) table.number(row, column);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(Csv, ReadsNamedColumnsIgnoringOrderCommentsBlankLinesAndCrlf) {
  const CsvTable t = CsvTable::parse("# a comment\r\nb, a ,extra\r\n\r\n2.5,-1e3,x\r\n  +4 ,0.125,\"q, r\"\n", "f.csv");
  ASSERT_EQ(t.rowCount(), 2u);
  EXPECT_EQ(t.number(0, "a"), -1000.0);
  EXPECT_EQ(t.number(0, "b"), 2.5);
  EXPECT_EQ(t.number(1, "b"), 4.0);
  EXPECT_EQ(t.number(1, "a"), 0.125);
  EXPECT_EQ(t.text(1, "extra"), "q, r");
  EXPECT_EQ(t.lineOf(0), 4u);
  EXPECT_EQ(t.lineOf(1), 5u);
  EXPECT_EQ(t.columnNumber("a"), 2u);
  EXPECT_EQ(t.where(1, "a"), "f.csv:5:2 (column \"a\")");
}

TEST(Csv, EmptyFileIsAnError) {
  EXPECT_EQ(errorOf(""), "f.csv: empty file, expected a CSV header row");
  EXPECT_EQ(errorOf("# only a comment\n\n"), "f.csv: empty file, expected a CSV header row");
}

TEST(Csv, RowWithWrongCellCountNamesTheLine) {
  EXPECT_EQ(errorOf("a,b\n1,2\n3\n"), "f.csv:3: 1 cells, but the header (line 1) has 2 columns");
}

TEST(Csv, NonNumericNanInfAndEmptyCellsNameFileLineAndColumn) {
  EXPECT_EQ(errorOf("a,b\n1,2\n3,abc\n", "b", 1), "f.csv:3:2 (column \"b\"): \"abc\" is not a number");
  EXPECT_EQ(errorOf("a,b\n1,2x\n", "b", 0), "f.csv:2:2 (column \"b\"): \"2x\" is not a number");
  EXPECT_EQ(errorOf("a,b\nnan,2\n", "a", 0), "f.csv:2:1 (column \"a\"): \"nan\" is not a finite number");
  EXPECT_EQ(errorOf("a,b\n-inf,2\n", "a", 0), "f.csv:2:1 (column \"a\"): \"-inf\" is not a finite number");
  EXPECT_EQ(errorOf("a,b\n,2\n", "a", 0), "f.csv:2:1 (column \"a\"): empty cell, expected a number");
  EXPECT_EQ(errorOf("a,b\n1e999,2\n", "a", 0), "f.csv:2:1 (column \"a\"): \"1e999\" is out of the range of a double");
}

TEST(Csv, MalformedHeaderAndQuotes) {
  EXPECT_EQ(errorOf("a,,b\n"), "f.csv:1:2: empty column name in the header");
  EXPECT_EQ(errorOf("a,b,a\n"), "f.csv:1:3: duplicate column name \"a\" in the header");
  EXPECT_EQ(errorOf("a,b\n\"1,2\n"), "f.csv:2:1: unterminated quoted cell");
  EXPECT_EQ(errorOf("a,b\n1,2\"3\n"), "f.csv:2:4: stray quote inside an unquoted cell");
  EXPECT_NE(errorOf(std::string("a,b\n1,\0\n", 8)).find("NUL"), std::string::npos);
}

TEST(Csv, MissingColumnsAreAllNamed) {
  const CsvTable t = CsvTable::parse("t,vx,power\n0,1,2\n", "log.csv");
  try {
    t.requireColumns({"t", "vx", "vy", "vz", "power"});
    FAIL() << "expected an error";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              "log.csv:1: missing column(s) \"vy\", \"vz\" (the header has: t, vx, power)");
  }
  EXPECT_THROW(t.number(0, "nope"), InvalidInput);
}

TEST(Csv, UnreadableFileNamesThePath) {
  try {
    CsvTable::read("/nonexistent/dir/x.csv");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/dir/x.csv: cannot open", 0), 0u) << e.what();
  }
}

TEST(Csv, FormatNumberRoundTripsExactly) {
  for (double v : {0.1, 3102.0, -1.0 / 3.0, 6.02214076e23, 5e-324}) {
    const std::string s = formatNumber(v);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
  }
  EXPECT_EQ(formatNumber(3102.0), "3102");
  EXPECT_EQ(formatNumber(0.1), "0.1");
}

TEST(Csv, AtomicWriteReplacesAndFailsWithoutLeavingAFile) {
  const std::string path = testing::TempDir() + "arena_atomic_test.txt";
  writeTextFileAtomically(path, "first");
  writeTextFileAtomically(path, "second");
  std::ifstream in(path);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "second");
  std::remove(path.c_str());
  EXPECT_THROW(writeTextFileAtomically("/nonexistent/dir/out.txt", "x"), InvalidInput);
}

}  // namespace
}  // namespace arena
