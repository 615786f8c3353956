#pragma once
/// @file The studies' files (docs/studies.md): one JSON object per line per run (JSON lines, mergeable by
/// concatenation), and the summaries of include/arena/study/analysis.hpp as JSON and Markdown.

#include <string>
#include <vector>

#include "arena/study/analysis.hpp"

namespace arena::study {

constexpr int kStudySchemaVersion = 1;

/// The column order of a record's "front" rows.
const std::vector<std::string>& frontColumns();

/// One record as one line of JSON (no newline).
std::string recordJson(const StudyRecord& record);
/// Parses one line; errors are InvalidInput "<where>: <field> ...".
StudyRecord parseRecord(const std::string& line, const std::string& where);
/// Reads a JSON-lines file (blank lines skipped); errors name "<path>:<line>".
std::vector<StudyRecord> readRecords(const std::string& path);
/// The same from the text of such a file; `source_name` names it in the errors ("<source_name>:<line>").
std::vector<StudyRecord> parseRecords(const std::string& text, const std::string& source_name);

/// The union of the runs: records with the same study, scenario and key must be the same run (same seed and
/// same budget; otherwise InvalidInput naming the key) and are kept once (the first). Sorted by study,
/// scenario, then objective / coefficients / risk and level, then run, so merging shards in any order gives
/// the same file.
std::vector<StudyRecord> mergeRecords(const std::vector<StudyRecord>& records);

/// Summaries as JSON documents (indented, newline-terminated).
std::string benchmarksJson(const Benchmarks& benchmarks);
std::string sensitivityJson(const SensitivitySummary& summary);
std::string risksJson(const RiskSummary& summary);

/// Markdown tables of the summaries (for docs/RESULTS.md).
std::string benchmarksMarkdown(const Benchmarks& benchmarks);
std::string sensitivityMarkdown(const SensitivitySummary& summary);
std::string risksMarkdown(const RiskSummary& summary);

/// The front of a result file written by `arena plan` (objectives and dense-check metrics of every member).
std::vector<FrontMember> readResultFront(const std::string& path);
/// A FrontQuality as JSON.
std::string qualityJson(const FrontQuality& quality, const Benchmarks& benchmarks);

}  // namespace arena::study
