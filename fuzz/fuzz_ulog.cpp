// libFuzzer harness: a PX4 ULog (include/arena/format/ulog.hpp) as `arena log` reads one, every column of every
// data message decoded as a number and as ulog2csv's text, the info values as text; then the same bytes as a file
// through the power model's and the mission risks' readers (`arena power extract`, `arena risks`).

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "arena/format/ulog.hpp"
#include "arena/io/telemetry_io.hpp"
#include "arena/power/flight_log.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes;
  if (!arena::fuzz::input(data, size, 1 << 20, bytes)) return -1;
  arena::fuzz::expectInvalidInputOnly([&] {
    std::size_t messages = 0;
    const arena::ulog::ULog log = arena::ulog::parseULog(
        data, size, "fuzz.ulg", [&](const arena::ulog::DataMessage& m) {
          ++messages;
          if (m.size < m.topic->min_size || m.size > m.topic->max_size) {
            std::fprintf(stderr, "a data message of %zu bytes outside its format's %zu..%zu\n", m.size,
                         m.topic->min_size, m.topic->max_size);
            std::abort();
          }
          for (const auto& c : m.topic->columns()) {
            if (c.offset + arena::ulog::typeSize(c.type) > m.size) {
              std::fprintf(stderr, "column %s beyond the message\n", c.name.c_str());
              std::abort();
            }
            (void)m.number(c);
            (void)m.text(c);
          }
        });
    std::uint64_t counted = 0;
    for (const auto& t : log.topics) counted += t.message_count;
    if (counted != messages) {
      std::fprintf(stderr, "%zu messages visited, %llu counted\n", messages, static_cast<unsigned long long>(counted));
      std::abort();
    }
    for (const auto& i : log.infos) (void)i.value.text();
    for (const auto& p : log.initial_parameters) (void)p.value.number();
    if (log.damage && log.damage->offset > size) std::abort();
  });
  // The same bytes as a file, as the commands read a log; ULog only (the CSV readers have their own harnesses).
  if (size >= 7 && std::equal(arena::ulog::kMagic.begin(), arena::ulog::kMagic.end(), data)) {
    const std::string path = arena::fuzz::writeScratch("fuzz.ulg", bytes);
    arena::fuzz::expectInvalidInputOnly([&] {
      const arena::FlightLog log = arena::readFlightLog(path);
      for (const auto& s : log.samples)
        if (!std::isfinite(s.power) || s.power < 0 || !s.velocity.allFinite()) std::abort();
    });
    arena::fuzz::expectInvalidInputOnly([&] {
      std::vector<std::string> notes;
      const std::vector<arena::TelemetrySample> samples = arena::readTelemetry(path, &notes);
      static const arena::RiskEstimatorSettings settings;
      for (const auto& s : samples) {
        const arena::MissionRisks r = arena::estimateRisks(s, settings);
        for (const double risk : {r.wind, r.communication, r.localization, r.battery})
          if (!(risk >= 0.0 && risk <= 1.0)) std::abort();
      }
    });
  }
  return 0;
}
