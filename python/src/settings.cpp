// The scenario and its settings: Scenario, PlannerSettings, ObjectiveSettings, VehicleLimits, Waypoint, Zone, Box,
// Risks, Coefficients, VehicleProfile; load_scenario and parse_scenario.
#include <cmath>
#include <string>

#include "arena/io/vehicle_profile_io.hpp"
#include "common.hpp"

namespace arena::python {

namespace {

/// Vectors and matrices read as numpy views of the field: `start.position[2] += 1` edits it.
constexpr py::return_value_policy kView = py::return_value_policy::reference_internal;

/// The seeds a scenario file holds exactly (it stores numbers as doubles), as the command line's --seed.
constexpr double kMaxSeed = 9e15;

std::uint64_t toSeed(const py::handle& value, const char* field) {
  if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value))
    throw InvalidInput(std::string(field) + " = " + std::string(py::repr(value)) + ": expected a whole number");
  const py::int_ number = py::reinterpret_borrow<py::int_>(value);
  if (number < py::int_(0) || number > py::int_(static_cast<long long>(kMaxSeed)))
    throw InvalidInput(std::string(field) + " = " + std::string(py::repr(number)) + ": must be in [0, 9000000000000000]");
  return number.cast<std::uint64_t>();
}

Vec3 toVec3(const py::handle& value, const std::string& field) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  } catch (const py::error_already_set&) {
  }
  if (!a || a.ndim() != 1 || a.shape(0) != 3)
    throw InvalidInput(field + " = " + std::string(py::repr(value)) + ": expected 3 numbers");
  return Vec3(a.at(0), a.at(1), a.at(2));
}

/// Control points as an (n, 5) array [x, y, z, v, w].
py::array_t<double> pointsArray(const std::vector<ControlPoint>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{5}});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto r = static_cast<py::ssize_t>(i);
    for (int k = 0; k < 3; ++k) a(r, k) = points[i].position[k];
    a(r, 3) = points[i].speed;
    a(r, 4) = points[i].weight;
  }
  return out;
}

std::vector<ControlPoint> pointsFrom(const py::handle& value, const std::string& field) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 2 || (a.shape(1) != 4 && a.shape(1) != 5))
    throw InvalidInput(field + ": expected an (n, 4) or (n, 5) array of [x, y, z, v(, w)] rows");
  std::vector<ControlPoint> points(static_cast<std::size_t>(a.shape(0)));
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    auto& p = points[static_cast<std::size_t>(i)];
    p.position = Vec3(r(i, 0), r(i, 1), r(i, 2));
    p.speed = r(i, 3);
    p.weight = a.shape(1) == 5 ? r(i, 4) : 1.0;
  }
  return points;
}

py::dict axisPowersDict(const AxisPowers& p) {
  py::dict d;
  d["positive_x"] = p.positive_x;
  d["negative_x"] = p.negative_x;
  d["positive_y"] = p.positive_y;
  d["negative_y"] = p.negative_y;
  d["ascent"] = p.ascent;
  d["descent"] = p.descent;
  return d;
}

AxisPowers axisPowersFrom(const py::dict& d) {
  AxisPowers p;
  for (const auto& [key, value] : d) {
    const std::string k = py::str(key);
    const double v = value.cast<double>();
    if (k == "positive_x") p.positive_x = v;
    else if (k == "negative_x") p.negative_x = v;
    else if (k == "positive_y") p.positive_y = v;
    else if (k == "negative_y") p.negative_y = v;
    else if (k == "ascent") p.ascent = v;
    else if (k == "descent") p.descent = v;
    else
      throw InvalidInput("axis_powers." + k +
                         ": unknown key (expected positive_x, negative_x, positive_y, negative_y, ascent, descent)");
  }
  return p;
}

/// A power model from a Python value: six coefficients [a, b, c, g, h, k] or a dict of the six axis powers.
QuadricPowerModel quadricFrom(const py::handle& value) {
  if (py::isinstance<py::dict>(value)) return QuadricPowerModel::fromAxisPowers(axisPowersFrom(value.cast<py::dict>()));
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 1 || a.shape(0) != 6)
    throw InvalidInput("power_model: expected the coefficients [a, b, c, g, h, k] or a dict of the six axis powers");
  return QuadricPowerModel({a.at(0), a.at(1), a.at(2), a.at(3), a.at(4), a.at(5)});
}

py::array_t<double> coefficientArray(const QuadricPowerModel& model) {
  const auto& c = model.coefficients();
  return py::array_t<double>(6, c.data());
}

/// The profile's power along `directions` ((3,) or (n, 3)) at `speeds` (a number or (n,)).
py::object profilePower(const VehicleProfile& profile, const py::array_t<double, py::array::forcecast>& directions,
                        const py::array_t<double, py::array::forcecast>& speeds) {
  if (directions.ndim() == 1) {
    if (directions.shape(0) != 3) throw InvalidInput("direction: expected 3 numbers or an (n, 3) array");
    if (speeds.ndim() != 0 && speeds.size() != 1) throw InvalidInput("speed: expected one number for one direction");
    return py::float_(profile.power(Vec3(directions.at(0), directions.at(1), directions.at(2)), *speeds.data()));
  }
  if (directions.ndim() != 2 || directions.shape(1) != 3)
    throw InvalidInput("direction: expected 3 numbers or an (n, 3) array");
  const py::ssize_t n = directions.shape(0);
  if (speeds.ndim() > 1 || (speeds.ndim() == 1 && speeds.shape(0) != n && speeds.shape(0) != 1))
    throw InvalidInput("speed: expected a number or one per direction");
  py::array_t<double> out(n);
  auto o = out.mutable_unchecked<1>();
  const auto d = directions.unchecked<2>();
  const double* s = speeds.data();
  const bool each = speeds.ndim() == 1 && speeds.shape(0) == n && n != 1;
  for (py::ssize_t i = 0; i < n; ++i) o(i) = profile.power(Vec3(d(i, 0), d(i, 1), d(i, 2)), each ? s[i] : s[0]);
  return std::move(out);
}

}  // namespace

MissionRisks toRisks(const py::handle& value) {
  MissionRisks risks;
  if (py::isinstance<MissionRisks>(value)) {
    risks = value.cast<MissionRisks>();
  } else if (py::isinstance<py::str>(value)) {
    risks = parseRisks(value.cast<std::string>(), MissionRisks{});
  } else if (py::isinstance<py::dict>(value)) {
    for (const auto& [key, v] : value.cast<py::dict>()) {
      const std::string k = py::str(key);
      const double number = v.cast<double>();
      if (k == "wind") risks.wind = number;
      else if (k == "communication") risks.communication = number;
      else if (k == "localization") risks.localization = number;
      else if (k == "battery") risks.battery = number;
      else
        throw InvalidInput("risks." + k + ": unknown risk (expected wind, communication, localization or battery)");
    }
  } else {
    throw py::type_error("risks: expected a Risks, a dict or text like \"wind=0.8,battery=0.3\", not " +
                         std::string(py::str(value.get_type().attr("__name__"))));
  }
  validateRisks(risks);
  return risks;
}

VotingCoefficients toCoefficients(const py::handle& value, const VotingCoefficients& base) {
  if (py::isinstance<VotingCoefficients>(value)) return value.cast<VotingCoefficients>();
  if (py::isinstance<py::str>(value)) return parseCoefficients(value.cast<std::string>(), base);
  if (py::isinstance<py::dict>(value)) {
    // The command line's parser: the same names, checks and messages.
    std::string text;
    for (const auto& [key, v] : value.cast<py::dict>())
      text += (text.empty() ? "" : ",") + std::string(py::str(key)) + "=" + shortestDecimal(v.cast<double>());
    return parseCoefficients(text, base);
  }
  throw py::type_error("base: expected a Coefficients, a dict or text like \"time=0.2,safety=0.5,energy=0.3\", not " +
                       std::string(py::str(value.get_type().attr("__name__"))));
}

void bindSettings(py::module_& m) {
  BoundStruct<MissionRisks>(m, "Risks", "Mission risks WR, CR, LR, BR, each in [0, 1].")
      .add("wind", &MissionRisks::wind, "WR")
      .add("communication", &MissionRisks::communication, "CR")
      .add("localization", &MissionRisks::localization, "LR")
      .add("battery", &MissionRisks::battery, "BR")
      .finish("Risks");

  BoundStruct<VotingCoefficients>(m, "Coefficients",
                                  "Selection weights k_T, k_S, k_E (base coefficients k_T0, k_S0, k_E0) and the arena "
                                  "selection's weight on clearance (0 in base coefficients and under the paper's vote).")
      .add("time", &VotingCoefficients::time, "k_T")
      .add("safety", &VotingCoefficients::safety, "k_S")
      .add("energy", &VotingCoefficients::energy, "k_E")
      .add("clearance", &VotingCoefficients::clearance, "the arena selection's k_C")
      .finish("Coefficients");

  BoundStruct<Waypoint>(m, "Waypoint", "A position (m) and a speed (m/s): the start or the goal.")
      .addProperty(
          "position", [](Waypoint& w) -> Vec3& { return w.position; },
          [](Waypoint& w, const py::object& v) { w.position = toVec3(v, "position"); }, "[x, y, z] in m", kView)
      .add("speed", &Waypoint::speed, "m/s")
      .finish("Waypoint");

  BoundStruct<Box3>(m, "Box", "An axis-aligned box: min and max corners (m).")
      .addProperty(
          "min", [](Box3& b) -> Vec3& { return b.min; }, [](Box3& b, const py::object& v) { b.min = toVec3(v, "min"); },
          "[x, y, z]", kView)
      .addProperty(
          "max", [](Box3& b) -> Vec3& { return b.max; }, [](Box3& b, const py::object& v) { b.max = toVec3(v, "max"); },
          "[x, y, z]", kView)
      .finish("Box");

  BoundStruct<OrientedBox> zone(m, "Zone",
                                "A non-insertion zone: an oriented box (centre, half extents along its axes, the "
                                "rotation whose columns are those axes).");
  zone.add("label", &OrientedBox::label, "name")
      .addProperty(
          "center", [](OrientedBox& z) -> Vec3& { return z.center; },
          [](OrientedBox& z, const py::object& v) { z.center = toVec3(v, "center"); }, "[x, y, z] (m)", kView)
      .addProperty(
          "half_extents", [](OrientedBox& z) -> Vec3& { return z.half_extents; },
          [](OrientedBox& z, const py::object& v) { z.half_extents = toVec3(v, "half_extents"); }, "(m)", kView)
      .addProperty(
          "rotation", [](OrientedBox& z) -> Eigen::Matrix3d& { return z.rotation; },
          [](OrientedBox& z, const py::object& v) {
            const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
            if (!a || a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3)
              throw InvalidInput("rotation = " + std::string(py::repr(v)) + ": expected a 3 x 3 matrix");
            for (int i = 0; i < 3; ++i)
              for (int j = 0; j < 3; ++j) z.rotation(i, j) = a.at(i, j);
          },
          "3 x 3, columns the box's axes", kView)
      .finish("Zone");
  zone.cls().def_static(
      "from_yaw_pitch_roll",
      [](const std::string& label, const py::object& center, const py::object& half_extents, double yaw_deg,
         double pitch_deg, double roll_deg) {
        const double rad = M_PI / 180.0;
        OrientedBox box = OrientedBox::fromYawPitchRoll(label, toVec3(center, "center"),
                                                        toVec3(half_extents, "half_extents"), yaw_deg * rad,
                                                        pitch_deg * rad, roll_deg * rad);
        box.validate("zone '" + label + "'");
        return box;
      },
      py::arg("label"), py::arg("center"), py::arg("half_extents"), py::arg("yaw_deg") = 0.0,
      py::arg("pitch_deg") = 0.0, py::arg("roll_deg") = 0.0,
      "A zone as the scenario file gives it (yaw_pitch_roll_deg: R = Rz(yaw) Ry(pitch) Rx(roll)).");

  BoundStruct<VehicleLimits>(m, "VehicleLimits", "The hard limits.")
      .add("max_speed", &VehicleLimits::max_speed, "v_max (m/s)")
      .add("max_acceleration", &VehicleLimits::max_acceleration, "a_max (m/s²)")
      .add("min_speed", &VehicleLimits::min_speed, "interior control speeds' lower bound and the time rule's floor (m/s)")
      .finish("VehicleLimits");

  BoundStruct<ObjectiveSettings>(m, "ObjectiveSettings", "The objectives' parameters (the scenario's `objectives`).")
      .add("sdf_radius_min", &ObjectiveSettings::sdf_radius_min, "r_sdf_min (m)")
      .add("sdf_radius_max", &ObjectiveSettings::sdf_radius_max, "r_sdf_max (m)")
      .add("zone_radius", &ObjectiveSettings::zone_radius, "r_ch_max (m)")
      .add("sdf_weight", &ObjectiveSettings::sdf_weight, "k_a")
      .add("zone_weight", &ObjectiveSettings::zone_weight, "k_b")
      .add("zone_aggregation", &ObjectiveSettings::zone_aggregation, "\"nearest\" or \"sum\"")
      .finish("ObjectiveSettings");

  // The scenario's `planner` block, field for field (docs/scenario-schema.md); a new field is one line.
  using P = PlannerSettings;
  BoundStruct<P>(m, "PlannerSettings", "The planner's hyperparameters (the scenario's `planner` block).")
      .add("method", &P::method, "\"arena\" or \"paper\" (the paper's method: every addition off)")
      .add("degree", &P::degree, "p")
      .add("node_spacing", &P::node_spacing, "δ_rope (m)")
      .add("generations", &P::generations, "N_gen")
      .add("population", &P::population, "N_pop")
      .add("samples", &P::samples, "N_nurbs")
      .add("position_sigma", &P::position_sigma, "σ of the Gaussian filter for positions (m)")
      .add("speed_sigma", &P::speed_sigma, "σ for speeds (m/s); < 0: v_max / 2")
      .add("seed_speed_levels", &P::seed_speed_levels, "the speed ladder's levels L (0: none)")
      .add("seed_speed_generation", &P::seed_speed_generation, "when the speed ladder enters")
      .add("seed_clearing_rounds", &P::seed_clearing_rounds, "rounds of clearing the rope (0: none)")
      .add("seed_clearing_step", &P::seed_clearing_step, "m")
      .add("seed_other_ropes", &P::seed_other_ropes, "other homotopy classes seeded")
      .add("seed_other_rope_levels", &P::seed_other_rope_levels, "their clearance ladder's levels")
      .add("seed_other_rope_step", &P::seed_other_rope_step, "m")
      .add("refinement_offspring", &P::refinement_offspring, "extreme refinement's offspring per generation")
      .add("refinement_start", &P::refinement_start, "its start, a fraction of N_gen")
      .add("min_weight", &P::min_weight, "NURBS weights' lower bound")
      .add("max_weight", &P::max_weight, "NURBS weights' upper bound")
      .add("crossover_probability", &P::crossover_probability, "SBX")
      .add("crossover_distribution", &P::crossover_distribution, "SBX η_c")
      .add("mutation_probability", &P::mutation_probability, "polynomial mutation, per variable")
      .add("mutation_distribution", &P::mutation_distribution, "polynomial mutation η_m")
      .add("optimizer", &P::optimizer, "\"nsga2\", \"pagmo-nsga2\", \"pagmo-moead\", \"pagmo-nspso\" or \"pagmo-maco\"")
      .add("constraint_handling", &P::constraint_handling, "\"constrained_domination\" or \"death_penalty\"")
      .add("seeding_time_limit", &P::seeding_time_limit, "s, RRT-Connect")
      .add("rrt_attempts", &P::rrt_attempts, "independent RRT-Connect runs")
      .add("rope_candidates", &P::rope_candidates, "of those, the runs shortened by the full rope")
      .add("lattice_spacing", &P::lattice_spacing, "m, the lattice candidate; 0: none")
      .add("rope", &P::rope, "\"arena\" or \"published\" (RRT-Rope as published); not a scenario key")
      .add("time_limit", &P::time_limit, "s for the whole plan, 0: none")
      .add("threads", &P::threads, "threads of the evaluations and the distance field")
      .add("dense_samples", &P::dense_samples, "rows of the dense check")
      .addProperty(
          "seed", [](const P& p) { return p.seed; }, [](P& p, const py::object& v) { p.seed = toSeed(v, "seed"); },
          "the seed, in [0, 9e15]")
      .addProperty(
          "warm_start",
          [](const P& p) {
            py::list out;
            for (const auto& guide : p.warm_start) out.append(pointsArray(guide));
            return out;
          },
          [](P& p, const py::iterable& guides) {
            p.warm_start.clear();
            for (const auto& g : guides) p.warm_start.push_back(pointsFrom(g, "warm_start"));
          },
          "guide paths, each an (n, 5) array [x, y, z, v, w]")
      .add("stall_generations", &P::stall_generations, "early stop: check every this many generations (0: never)")
      .add("stall_tolerance", &P::stall_tolerance, "early stop: relative improvement")
      .add("start_tangent_length", &P::start_tangent_length, "m, with a pinned start direction")
      .finish("PlannerSettings");

  // The vehicle profile (docs/power-model.md).
  py::class_<SpeedDependentPowerModel>(m, "SpeedDependentPowerModel",
                                       "Power by direction and speed: quadrics at several cruise speeds and a hover "
                                       "power, linear in speed between them.")
      .def(py::init([](double hover_power, const py::iterable& cruise) {
             std::vector<CruiseQuadric> quadrics;
             for (const auto& entry : cruise) {
               const auto pair = entry.cast<py::tuple>();
               if (pair.size() != 2) throw InvalidInput("cruise: expected (speed, power model) pairs");
               quadrics.push_back({pair[0].cast<double>(), quadricFrom(pair[1])});
             }
             return SpeedDependentPowerModel(hover_power, std::move(quadrics));
           }),
           py::arg("hover_power"), py::arg("cruise"),
           "cruise: (speed, model) pairs, each model six coefficients [a, b, c, g, h, k] or a dict of axis powers.")
      .def_property_readonly("hover_power", &SpeedDependentPowerModel::hoverPower, "W")
      .def_property_readonly(
          "cruise",
          [](const SpeedDependentPowerModel& s) {
            py::list out;
            for (const auto& c : s.cruise()) out.append(py::make_tuple(c.speed, coefficientArray(c.model)));
            return out;
          },
          "(speed, coefficients [a, b, c, g, h, k]) by increasing speed");

  py::class_<VehicleProfile>(m, "VehicleProfile",
                             "A vehicle: mass, limits and its steady power model (share/vehicles/*.yaml).")
      .def(py::init<>())
      .def_readwrite("name", &VehicleProfile::name)
      .def_readwrite("description", &VehicleProfile::description)
      .def_readwrite("mass_kg", &VehicleProfile::mass_kg)
      .def_readwrite("max_speed", &VehicleProfile::max_speed, "v_max (m/s)")
      .def_readwrite("max_acceleration", &VehicleProfile::max_acceleration, "a_max (m/s²)")
      .def_readwrite("cruise_speed", &VehicleProfile::cruise_speed, "m/s, the speed of the quadric's flights")
      .def_property(
          "power_model", [](const VehicleProfile& v) { return coefficientArray(v.power_model); },
          [](VehicleProfile& v, const py::object& value) { v.power_model = quadricFrom(value); },
          "The quadric's coefficients [a, b, c, g, h, k]; set them, or a dict of the six axis powers")
      .def_property_readonly(
          "axis_powers", [](const VehicleProfile& v) { return axisPowersDict(v.power_model.axisPowers()); },
          "The quadric's six axis powers (W)")
      .def_readwrite("speed_dependent", &VehicleProfile::speed_dependent,
                     "SpeedDependentPowerModel or None (then power() is the quadric's, which ignores speed)")
      .def("power", &profilePower, py::arg("direction"), py::arg("speed"),
           "Steady power (W) along direction(s) (3,) or (n, 3) at speed(s) (m/s).")
      .def("to_yaml", &vehicleProfileYaml, "The profile file's YAML text.")
      .def("copy", [](const VehicleProfile& v) { return VehicleProfile(v); })
      .def("__copy__", [](const VehicleProfile& v) { return VehicleProfile(v); })
      .def("__deepcopy__", [](const VehicleProfile& v, const py::dict&) { return VehicleProfile(v); }, py::arg("memo"))
      .def("__repr__", [](const VehicleProfile& v) {
        return "VehicleProfile(name='" + v.name + "', mass_kg=" + shortestDecimal(v.mass_kg) +
               ", max_speed=" + shortestDecimal(v.max_speed) + ", max_acceleration=" +
               shortestDecimal(v.max_acceleration) + (v.speed_dependent ? ", speed_dependent" : "") + ")";
      });

  py::class_<Scenario>(m, "Scenario",
                       "A planning query and everything that shapes its plan (docs/scenario-schema.md). Edit the "
                       "fields in place (scenario.planner.generations = 200) or assign them; plan() validates.")
      .def_readonly("file", &Scenario::file, "the scenario file (as given)")
      .def_readwrite("name", &Scenario::name)
      .def_readwrite("description", &Scenario::description)
      .def_readwrite("map_file", &Scenario::map_file, "the Octomap, resolved against the scenario's folder")
      .def_readwrite("unknown_space", &Scenario::unknown_space, "\"free\" or \"occupied\"")
      .def_property(
          "bounds", [](const Scenario& s) { return s.bounds; },
          [](Scenario& s, const std::optional<Box3>& b) { s.bounds = b; },
          "Box, or None for the map's occupied extent (a copy: assign a Box to change it)")
      .def_readwrite("robot_radius", &Scenario::robot_radius, "m")
      .def_readwrite("field_resolution", &Scenario::field_resolution, "m; <= 0: from the map")
      .def_readwrite("field_max_distance", &Scenario::field_max_distance, "m; < 0: sdf_radius_max + 1")
      .def_property(
          "vehicle", [](Scenario& s) -> VehicleProfile& { return s.vehicle; },
          [](Scenario& s, const VehicleProfile& v) {
            // As the scenario reader does: the vehicle sets v_max and a_max.
            s.vehicle = v;
            s.limits.max_speed = v.max_speed;
            s.limits.max_acceleration = v.max_acceleration;
          },
          py::return_value_policy::reference_internal,
          "VehicleProfile. Assigning one sets limits.max_speed and limits.max_acceleration from it, as the scenario "
          "file's `vehicle` does; editing the profile in place does not")
      .def_readwrite("limits", &Scenario::limits, "VehicleLimits")
      .def_readwrite("start", &Scenario::start, "Waypoint")
      .def_readwrite("goal", &Scenario::goal, "Waypoint")
      .def_readwrite("zones", &Scenario::zones, "list of Zone (a copy: assign a list to change them)")
      .def_readwrite("objectives", &Scenario::objectives, "ObjectiveSettings")
      .def_readwrite("planner", &Scenario::planner, "PlannerSettings")
      .def_readwrite("risks", &Scenario::risks, "Risks")
      .def_readwrite("base_coefficients", &Scenario::base_coefficients, "Coefficients (k_T0, k_S0, k_E0)")
      .def_readwrite("selection", &Scenario::selection, "\"arena\" or \"paper\": the rule that picks the flown trajectory")
      .def("copy", [](const Scenario& s) { return Scenario(s); }, "An independent copy.")
      .def("__copy__", [](const Scenario& s) { return Scenario(s); })
      .def("__deepcopy__", [](const Scenario& s, const py::dict&) { return Scenario(s); }, py::arg("memo"))
      .def("__repr__", [](const Scenario& s) {
        return "Scenario(name='" + s.name + "', file='" + s.file + "', generations=" +
               std::to_string(s.planner.generations) + ", seed=" + std::to_string(s.planner.seed) + ")";
      });

  m.def(
      "load_scenario",
      [](const std::filesystem::path& file) {
        const std::string path = file.string();
        return namingMissingFiles({path}, [&] { return loadScenario(path); });
      },
      py::arg("path"),
      "Reads a scenario file (YAML) as `arena plan` does. ValueError with the command line's message on bad input; "
      "FileNotFoundError when the file is missing.");
  m.def("parse_scenario", &parseScenario, py::arg("text"), py::arg("path") = "<string>",
        "A scenario from YAML text; `path` names it in messages and resolves its relative paths (the map).");
}

}  // namespace arena::python
