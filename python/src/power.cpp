// arena.power: a vehicle's power model from its steady flights (fit, validate, as `arena power fit|validate`), and
// vehicle profiles (load, parse, save, the profiles shipped).
#include <cmath>
#include <sstream>

#include "arena/format/csv.hpp"
#include "arena/io/vehicle_profile_io.hpp"
#include "arena/power/power_model_fit.hpp"
#include "arena/power/power_validation.hpp"
#include "arena/power/steady_flight.hpp"
#include "common.hpp"

namespace arena::python {

namespace {

struct Flights {
  std::vector<SteadyFlight> flights;
  std::string source;  ///< the file, or "flights" for an array
};

bool isPath(const py::handle& value) {
  return py::isinstance<py::str>(value) || py::isinstance(value, py::module_::import("os").attr("PathLike"));
}

/// Steady flights from a flight table CSV path, an (n, 4) or (n, 5) array [vx, vy, vz, power(, duration)], or
/// columns (a dict or pandas DataFrame with vx, vy, vz, power and optionally duration and label).
Flights flightsFrom(const py::handle& table) {
  Flights out;
  if (isPath(table)) {
    out.source = py::str(py::module_::import("os").attr("fspath")(table));
    out.flights = namingMissingFiles({out.source}, [&] { return readFlightTable(out.source); });
    return out;
  }
  out.source = "flights";
  const bool columns = py::hasattr(table, "keys") && !py::isinstance<py::array>(table);
  py::array_t<double, py::array::c_style | py::array::forcecast> rows;
  std::vector<std::string> labels;
  if (columns) {
    const py::object t = py::reinterpret_borrow<py::object>(table);
    const auto has = [&](const char* key) { return t.attr("__contains__")(key).cast<bool>(); };
    for (const char* key : {"vx", "vy", "vz", "power"})
      if (!has(key)) throw InvalidInput(std::string("flights: no column '") + key + "' (need vx, vy, vz, power)");
    const py::module_ np = py::module_::import("numpy");
    py::list stack;
    for (const char* key : {"vx", "vy", "vz", "power"}) stack.append(np.attr("asarray")(t[key], "float64"));
    if (has("duration")) stack.append(np.attr("asarray")(t["duration"], "float64"));
    rows = np.attr("column_stack")(stack);
    if (has("label"))
      for (const auto& l : t["label"]) labels.push_back(py::str(l));
  } else {
    rows = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(table);
  }
  if (!rows || rows.ndim() != 2 || (rows.shape(1) != 4 && rows.shape(1) != 5))
    throw InvalidInput("flights: expected a flight table file, an (n, 4) or (n, 5) array [vx, vy, vz, power(, "
                       "duration)] or columns vx, vy, vz, power(, duration, label)");
  // Through the table reader: the same checks and messages as a file's rows.
  std::ostringstream csv;
  csv.precision(17);
  csv << "label,vx,vy,vz,power" << (rows.shape(1) == 5 ? ",duration" : "") << '\n';
  const auto r = rows.unchecked<2>();
  for (py::ssize_t i = 0; i < rows.shape(0); ++i) {
    const auto k = static_cast<std::size_t>(i);
    csv << (k < labels.size() ? labels[k] : "row" + std::to_string(i + 1));
    for (py::ssize_t c = 0; c < rows.shape(1); ++c) csv << ',' << r(i, c);
    csv << '\n';
  }
  out.flights = parseFlightTable(csv.str(), out.source);
  return out;
}

/// Runs `fit`, its errors naming `source` (as the command line's fromFile).
template <typename Fit>
auto naming(const std::string& source, Fit fit) {
  try {
    return fit();
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    if (what.rfind(source, 0) == 0) throw;
    throw InvalidInput(source + ": " + what);
  }
}

std::string fixed(double v, int decimals = 2) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, v);
  return buffer;
}

/// runFit of apps/power_command.cpp: the quadric of the main speed group, the speed-dependent model when the
/// flights were flown at several speeds.
VehicleProfile fitProfile(const py::handle& table, double mass_kg, const std::string& name,
                          const std::string& description, std::optional<double> max_speed, double max_acceleration,
                          std::optional<double> cruise_speed, std::optional<double> hover_power, bool axes_only,
                          const std::string& residual, bool speed_dependent) {
  require(mass_kg > 0.0 && std::isfinite(mass_kg), "mass_kg", mass_kg,
          "the vehicle profile needs the vehicle's mass in kg, e.g. mass_kg=20");
  require(max_acceleration > 0.0, "max_acceleration", max_acceleration, "must be positive (m/s^2)");
  if (max_speed) require(*max_speed > 0.0, "max_speed", *max_speed, "must be positive (m/s)");
  if (cruise_speed) require(*cruise_speed > 0.0, "cruise_speed", *cruise_speed, "must be positive (m/s)");
  require(residual == "power" || residual == "algebraic", "residual", residual, "must be \"power\" or \"algebraic\"");
  const Flights f = flightsFrom(table);
  QuadricFitOptions options;
  options.residual = residual == "power" ? FitResidual::power : FitResidual::algebraic;
  options.axes_only = axes_only;
  const std::vector<SpeedGroup> groups = groupBySpeed(f.flights);
  if (groups.empty())
    throw InvalidInput(f.source + ": only hover flights (speed below " + describe(kHoverSpeed) +
                       " m/s): the quadric needs moving flights");
  const double wanted = cruise_speed.value_or(0.0);
  std::size_t main = 0;
  for (std::size_t g = 1; g < groups.size(); ++g) {
    const auto better = [&](std::size_t i, std::size_t j) {
      if (wanted > 0.0) return std::fabs(groups[i].speed - wanted) < std::fabs(groups[j].speed - wanted);
      if (groups[i].flights.size() != groups[j].flights.size()) return groups[i].flights.size() > groups[j].flights.size();
      return std::fabs(groups[i].speed - 2.0) < std::fabs(groups[j].speed - 2.0);
    };
    if (better(g, main)) main = g;
  }
  if (wanted > 0.0 && std::fabs(groups[main].speed - wanted) > 0.1 * wanted)
    throw InvalidInput("cruise_speed = " + describe(wanted) + " m/s: no flights at that speed (nearest " +
                       describe(groups[main].speed) + " m/s)");
  const SpeedGroup& cruise = groups[main];
  const QuadricFit fit = naming(f.source, [&] { return fitQuadric(cruise.flights, options); });

  VehicleProfile profile;
  profile.name = name;
  profile.mass_kg = mass_kg;
  profile.cruise_speed = cruise.speed;
  profile.max_acceleration = max_acceleration;
  profile.power_model = fit.model;
  const bool several = groups.size() > 1 && speed_dependent;
  if (several)
    profile.speed_dependent = naming(f.source, [&] { return fitSpeedDependentPowerModel(f.flights, hover_power, options); });
  profile.max_speed = max_speed ? *max_speed : several ? groups.back().speed : 2.0;
  std::ostringstream text;
  if (!description.empty()) text << description << " ";
  text << "Fitted by arena.power.fit from " << f.source << ": quadric at " << fixed(cruise.speed, 3) << " m/s by "
       << fit.method << ", RMS residual " << fixed(fit.rms_residual, 3) << " W";
  if (several)
    text << "; speed-dependent model from " << groups.size() << " cruise speeds, hover power "
         << fixed(profile.speed_dependent->hoverPower(), 2) << " W";
  text << ". max_speed " << (max_speed ? "given" : several ? "= highest flown speed" : "= paper default")
       << ", max_acceleration " << (max_acceleration == 2.2 ? "= paper default" : "given") << ".";
  profile.description = text.str();
  // A profile that would not load is never returned.
  parseVehicleProfile(vehicleProfileYaml(profile), "fitted profile");
  return profile;
}

py::dict quadricFitDict(const QuadricFit& fit) {
  py::dict d;
  d["power_model"] = py::array_t<double>(6, fit.model.coefficients().data());
  d["method"] = fit.method;
  d["flight_count"] = fit.flight_count;
  d["rms_residual"] = fit.rms_residual;
  d["max_residual"] = fit.max_residual;
  d["iterations"] = fit.iterations;
  return d;
}

/// runValidate of apps/power_command.cpp: the profile on the table's moving flights (its axis flights left out unless
/// include_axes), or without a profile the paper's protocol (the closed form on the six axis flights).
PowerValidation validateOn(const py::handle& table, const std::optional<VehicleProfile>& vehicle, bool include_axes) {
  const Flights f = flightsFrom(table);
  std::vector<SteadyFlight> moving;
  for (const auto& flight : f.flights)
    if (!flight.isHover()) moving.push_back(flight);
  VehicleProfile profile;
  if (vehicle) {
    profile = *vehicle;
  } else {
    const std::vector<SteadyFlight> axes = naming(f.source, [&] { return selectAxisFlights(moving); });
    profile.name = "axis-fit";
    profile.power_model = naming(f.source, [&] { return fitQuadric(axes).model; });
    profile.cruise_speed = axes.front().speed();
  }
  return naming(f.source, [&] { return validateVehicleProfile(profile, moving, !include_axes); });
}

}  // namespace

void bindPower(py::module_& m) {
  py::module_ power = m.def_submodule("power", "Power models from steady flights, and vehicle profiles.");

  py::class_<PowerValidation>(power, "PowerValidation",
                              "A power model's agreement with held-out flights (paper Sec. V, Bland–Altman).")
      .def_readonly("count", &PowerValidation::count, "flights in the statistics")
      .def_readonly("mean_difference", &PowerValidation::mean_difference, "W, measured - model")
      .def_readonly("sd_difference", &PowerValidation::sd_difference, "W (n - 1)")
      .def_readonly("lower_limit", &PowerValidation::lower_limit, "W, mean - 1.96 SD")
      .def_readonly("upper_limit", &PowerValidation::upper_limit, "W, mean + 1.96 SD")
      .def_readonly("mean_absolute_error", &PowerValidation::mean_absolute_error, "W")
      .def_readonly("rms_error", &PowerValidation::rms_error, "W")
      .def_readonly("max_absolute_error", &PowerValidation::max_absolute_error, "W")
      .def_readonly("power_range", &PowerValidation::power_range, "W, measured, all flights")
      .def_readonly("bias_percent_of_range", &PowerValidation::bias_percent_of_range)
      .def_readonly("mae_percent_of_range", &PowerValidation::mae_percent_of_range)
      .def_property_readonly(
          "measured",
          [](const PowerValidation& v) {
            std::vector<double> out;
            for (const auto& p : v.points) out.push_back(p.flight.power);
            return py::array_t<double>(static_cast<py::ssize_t>(out.size()), out.data());
          },
          "W, every flight of the table (moving), in order")
      .def_property_readonly(
          "model",
          [](const PowerValidation& v) {
            std::vector<double> out;
            for (const auto& p : v.points) out.push_back(p.model_power);
            return py::array_t<double>(static_cast<py::ssize_t>(out.size()), out.data());
          },
          "W, the model along each flight")
      .def_property_readonly(
          "used_for_fit",
          [](const PowerValidation& v) {
            py::array_t<bool> out(static_cast<py::ssize_t>(v.points.size()));
            auto a = out.mutable_unchecked<1>();
            for (std::size_t i = 0; i < v.points.size(); ++i) a(static_cast<py::ssize_t>(i)) = v.points[i].used_for_fit;
            return out;
          },
          "flights left out of the statistics")
      .def("summary", &validationSummary, "The text `arena power validate` prints.")
      .def("__repr__", [](const PowerValidation& v) {
        return "PowerValidation(count=" + std::to_string(v.count) + ", mean_difference=" +
               shortestDecimal(v.mean_difference) + ", mean_absolute_error=" + shortestDecimal(v.mean_absolute_error) +
               ")";
      });

  power.def(
      "read_flights",
      [](const py::object& path) {
        const Flights f = flightsFrom(path);
        const auto n = static_cast<py::ssize_t>(f.flights.size());
        py::array_t<double> rows({n, py::ssize_t{5}});
        auto a = rows.mutable_unchecked<2>();
        py::list labels;
        for (py::ssize_t i = 0; i < n; ++i) {
          const SteadyFlight& s = f.flights[static_cast<std::size_t>(i)];
          for (int k = 0; k < 3; ++k) a(i, k) = s.velocity[k];
          a(i, 3) = s.power;
          a(i, 4) = s.duration;
          labels.append(s.label);
        }
        py::dict out;
        out["vx"] = rows[py::make_tuple(py::slice(0, n, 1), 0)];
        out["vy"] = rows[py::make_tuple(py::slice(0, n, 1), 1)];
        out["vz"] = rows[py::make_tuple(py::slice(0, n, 1), 2)];
        out["power"] = rows[py::make_tuple(py::slice(0, n, 1), 3)];
        out["duration"] = rows[py::make_tuple(py::slice(0, n, 1), 4)];
        out["label"] = labels;
        return out;
      },
      py::arg("path"),
      "A flight table CSV (docs/power-model.md) as columns: vx, vy, vz (m/s), power (W), duration (s) as numpy "
      "arrays and label as a list; pandas.DataFrame(read_flights(path)) makes a frame of it.");

  power.def("fit", &fitProfile, py::arg("flights"), py::arg("mass_kg"), py::arg("name") = "fitted",
            py::arg("description") = "", py::arg("max_speed") = py::none(), py::arg("max_acceleration") = 2.2,
            py::arg("cruise_speed") = py::none(), py::arg("hover_power") = py::none(), py::arg("axes_only") = false,
            py::arg("residual") = "power", py::arg("speed_dependent") = true,
            R"doc(A vehicle profile fitted from steady flights, as `arena power fit` fits it.

flights: a flight table CSV path, an (n, 4) or (n, 5) array [vx, vy, vz, power(, duration)], or columns (a dict or
pandas DataFrame) vx, vy, vz, power (duration, label). The quadric is fitted on the speed group of cruise_speed
(None: the group with the most flights); with flights at several speeds the speed-dependent model too (unless
speed_dependent=False). residual: "power" (Levenberg-Marquardt on watts) or "algebraic".)doc");

  power.def(
      "fit_quadric",
      [](const py::object& flights, bool axes_only, const std::string& residual) {
        require(residual == "power" || residual == "algebraic", "residual", residual, "must be \"power\" or \"algebraic\"");
        const Flights f = flightsFrom(flights);
        QuadricFitOptions options;
        options.axes_only = axes_only;
        options.residual = residual == "power" ? FitResidual::power : FitResidual::algebraic;
        return quadricFitDict(naming(f.source, [&] { return fitQuadric(f.flights, options); }));
      },
      py::arg("flights"), py::arg("axes_only") = false, py::arg("residual") = "power",
      "The paper's quadric fitted to these (moving) flights: power_model [a, b, c, g, h, k], method, flight_count, "
      "rms_residual, max_residual (W), iterations.");

  power.def("validate", &validateOn, py::arg("flights"), py::arg("vehicle") = py::none(),
            py::arg("include_axes") = false,
            "A power model's agreement with the table's moving flights, as `arena power validate`: the vehicle's "
            "(its six axis flights left out of the statistics unless include_axes), or with vehicle=None the "
            "paper's protocol, the closed form on the table's six axis flights validated on the others.");

  const auto looksLikePath = [](const std::string& s) {
    const auto ends = [&](const char* suffix) {
      const std::string x = suffix;
      return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
    };
    return s.find('/') != std::string::npos || ends(".yaml") || ends(".yml");
  };
  power.def(
      "load_vehicle",
      [looksLikePath](const std::string& name_or_path) {
        return namingMissingFiles(looksLikePath(name_or_path) ? std::vector<std::string>{name_or_path}
                                                               : std::vector<std::string>{},
                                  [&] { return loadVehicleProfile(name_or_path); });
      },
      py::arg("name_or_path"),
      "A vehicle profile by name (arena.power.vehicles()) or from a .yaml file.");
  power.def("parse_vehicle", &parseVehicleProfile, py::arg("text"), py::arg("source") = "<string>",
            "A vehicle profile from YAML text.");
  power.def(
      "save_vehicle",
      [](const VehicleProfile& profile, const std::filesystem::path& file) {
        const std::string path = file.string();
        const std::string yaml = vehicleProfileYaml(profile);
        parseVehicleProfile(yaml, path);  // a profile that would not load is never written
        writeTextFileAtomically(path, yaml);
      },
      py::arg("profile"), py::arg("path"), "Writes the profile as YAML (the file load_vehicle reads).");
  power.def("vehicles", &availableVehicleProfiles, "The names of the profiles shipped (share/vehicles).");
}

}  // namespace arena::python
