// libFuzzer harness: a study file (JSON lines, include/arena/io/study_io.hpp) as `arena study merge` and the
// study analyses read one: its records, their merge, the benchmark, sensitivity and risk summaries with their
// JSON, Markdown and plots.

#include <set>

#include "arena/io/study_io.hpp"
#include "arena/io/study_plots.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text;
  if (!arena::fuzz::input(data, size, 1 << 15, text)) return -1;
  using namespace arena::study;
  arena::fuzz::expectInvalidInputOnly([&] {
    const std::vector<StudyRecord> records = mergeRecords(parseRecords(text, "runs.jsonl"));
    if (records.empty()) return;
    // As `arena study` analyses each scenario: here the first one's.
    std::vector<StudyRecord> benchmark_runs;
    for (const StudyRecord& r : records)
      if (r.task.kind == StudyKind::benchmark && r.scenario == records.front().scenario) benchmark_runs.push_back(r);
    std::optional<Benchmarks> benchmarks;
    if (!benchmark_runs.empty()) {
      const Benchmarks b = summariseBenchmarks(benchmark_runs);
      benchmarksJson(b);
      benchmarksMarkdown(b);
      if (b.complete()) benchmarks = b;
    }
    std::vector<StudyRecord> mine;
    std::set<StudyKind> kinds;
    for (const StudyRecord& r : records)
      if (r.scenario == records.front().scenario) {
        mine.push_back(r);
        kinds.insert(r.task.kind);
      }
    if (kinds.count(StudyKind::sensitivity)) arena::fuzz::expectInvalidInputOnly([&] {
      const SensitivitySummary s = summariseSensitivity(mine, benchmarks);
      sensitivityJson(s);
      sensitivityMarkdown(s);
      for (const auto& plot : sensitivityPlots(s)) plot.svg();
    });
    if (kinds.count(StudyKind::risks)) arena::fuzz::expectInvalidInputOnly([&] {
      const RiskSummary s = summariseRisks(mine, benchmarks);
      risksJson(s);
      risksMarkdown(s);
      for (const auto& plot : riskPlots(s)) plot.svg();
      riskMinClearancePlot(s).svg();
    });
  });
  return 0;
}
