// libFuzzer harness: a telemetry file (CSV, include/arena/io/telemetry_io.hpp) as `arena risks` and `arena mission`
// read one, and the four risks of every sample as the risk estimator computes them.

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "arena/io/telemetry_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text;
  if (!arena::fuzz::input(data, size, 1 << 16, text)) return -1;
  static const arena::RiskEstimatorSettings settings;
  arena::fuzz::expectInvalidInputOnly([&] {
    const std::vector<arena::TelemetrySample> samples = arena::parseTelemetry(text, "telemetry.csv");
    for (const arena::TelemetrySample& sample : samples) {
      for (const double needed : {-1.0, 0.5 * sample.battery_energy_J}) {
        const arena::MissionRisks r = arena::estimateRisks(sample, settings, needed);
        for (const double risk : {r.wind, r.communication, r.localization, r.battery}) {
          if (!(risk >= 0.0 && risk <= 1.0)) {
            std::fprintf(stderr, "an accepted sample gives a risk of %g\n", risk);
            std::abort();
          }
        }
      }
    }
  });
  return 0;
}
