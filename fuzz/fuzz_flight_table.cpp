// libFuzzer harness: a flight table (CSV, include/arena/power/steady_flight.hpp) as `arena power fit` and
// `arena power validate` read one, then the fits of the power model to its flights.

#include "arena/power/power_model_fit.hpp"
#include "arena/power/steady_flight.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text;
  if (!arena::fuzz::input(data, size, 1 << 16, text)) return -1;
  arena::fuzz::expectInvalidInputOnly([&] {
    const std::vector<arena::SteadyFlight> flights = arena::parseFlightTable(text, "flights.csv");
    // The fits are iterative: a few hundred flights bound the work (a real table has tens).
    if (flights.size() > 256) return;
    arena::fuzz::expectInvalidInputOnly([&] { arena::fitQuadric(flights); });
    arena::fuzz::expectInvalidInputOnly([&] {
      arena::QuadricFitOptions axes;
      axes.axes_only = true;
      arena::fitQuadric(flights, axes);
    });
    arena::fitSpeedDependentPowerModel(flights);
  });
  return 0;
}
