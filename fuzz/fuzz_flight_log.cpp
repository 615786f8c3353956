// libFuzzer harness: a flight log (time-series CSV, include/arena/power/flight_log.hpp) as `arena power extract`
// reads one, its steady segments, and the log written back, which must read again.

#include <cstdio>
#include <cstdlib>

#include "arena/power/flight_log.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text;
  if (!arena::fuzz::input(data, size, 1 << 16, text)) return -1;
  arena::fuzz::expectInvalidInputOnly([&] {
    const arena::FlightLog log = arena::parseFlightLog(text, "log.csv");
    arena::fuzz::expectInvalidInputOnly([&] { arena::extractSteadyFlights(log); });
    const std::string written = arena::flightLogCsv(log);
    try {
      arena::parseFlightLog(written, "written log");
    } catch (const arena::InvalidInput& e) {
      std::fprintf(stderr, "the written log does not read back: %s\n", e.what());
      std::abort();
    }
  });
  return 0;
}
