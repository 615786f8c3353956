// What the binding files of the module `arena` share: error translation, the enums as strings, the Python views
// of a plan's result and the conversions from Python values (risks and coefficients as objects, dicts or the
// command line's text). docs/python.md describes the API.
#pragma once

#include <algorithm>
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "arena/core/error.hpp"
#include "arena/environment/occupancy_grid.hpp"
#include "arena/init/rope_shortcut.hpp"
#include "arena/io/result_io.hpp"
#include "arena/io/scenario_io.hpp"
#include "arena/objectives/objective_settings.hpp"
#include "arena/optimize/nsga2.hpp"
#include "arena/planner/planner.hpp"
#include "arena/select/vote.hpp"

namespace arena::python {

namespace py = pybind11;

/// Raised as FileNotFoundError with the library's message.
class MissingFile : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs `call`; an InvalidInput from it becomes MissingFile when one of `files` does not exist (the library
/// reports a missing file as bad input, with the message the command line prints).
template <typename Call>
decltype(auto) namingMissingFiles(const std::vector<std::string>& files, Call&& call) {
  try {
    return call();
  } catch (const InvalidInput& e) {
    std::error_code ec;
    for (const std::string& file : files)
      if (!file.empty() && !std::filesystem::exists(file, ec)) throw MissingFile(e.what());
    throw;
  }
}

/// The library's enums in Python are their names in scenarios and results ("nsga2", "arena", "free", ...).
template <typename E>
struct EnumNames;  // static std::string name(E); static E parse(const std::string&) (InvalidInput otherwise)

template <>
struct EnumNames<Optimizer> {
  static std::string name(Optimizer o) { return optimizerName(o); }
  static Optimizer parse(const std::string& text) { return parseOptimizer(text); }
};
template <>
struct EnumNames<PlannerMethod> {
  static std::string name(PlannerMethod m) { return plannerMethodName(m); }
  static PlannerMethod parse(const std::string& text) { return parsePlannerMethod(text); }
};
template <>
struct EnumNames<SelectionMethod> {
  static std::string name(SelectionMethod m) { return toString(m); }
  static SelectionMethod parse(const std::string& text) {
    if (const auto m = parseSelectionMethod(text)) return *m;
    throw InvalidInput("selection = '" + text + "': expected arena or paper");
  }
};

/// An enum with a fixed list of names, spelled and refused as the scenario reader does.
template <typename E, std::size_t N>
struct NamedEnum {
  static std::string name(E value, const std::array<std::pair<const char*, E>, N>& names) {
    for (const auto& [text, e] : names)
      if (e == value) return text;
    return "?";
  }
  static E parse(const std::string& text, const std::array<std::pair<const char*, E>, N>& names, const char* field) {
    std::string accepted;
    for (const auto& [name, e] : names) {
      if (text == name) return e;
      accepted += (accepted.empty() ? "" : " or ") + std::string(name);
    }
    throw InvalidInput(std::string(field) + " = '" + text + "': expected " + accepted);
  }
};

template <>
struct EnumNames<ConstraintHandling> {
  static constexpr std::array<std::pair<const char*, ConstraintHandling>, 2> kNames{
      {{"constrained_domination", ConstraintHandling::constrained_domination},
       {"death_penalty", ConstraintHandling::death_penalty}}};
  static std::string name(ConstraintHandling v) { return NamedEnum<ConstraintHandling, 2>::name(v, kNames); }
  static ConstraintHandling parse(const std::string& t) {
    return NamedEnum<ConstraintHandling, 2>::parse(t, kNames, "planner.constraint_handling");
  }
};
template <>
struct EnumNames<RopeVariant> {
  static constexpr std::array<std::pair<const char*, RopeVariant>, 2> kNames{
      {{"arena", RopeVariant::arena}, {"published", RopeVariant::published}}};
  static std::string name(RopeVariant v) { return NamedEnum<RopeVariant, 2>::name(v, kNames); }
  static RopeVariant parse(const std::string& t) { return NamedEnum<RopeVariant, 2>::parse(t, kNames, "planner.rope"); }
};
template <>
struct EnumNames<UnknownSpace> {
  static constexpr std::array<std::pair<const char*, UnknownSpace>, 2> kNames{
      {{"free", UnknownSpace::free}, {"occupied", UnknownSpace::occupied}}};
  static std::string name(UnknownSpace v) { return NamedEnum<UnknownSpace, 2>::name(v, kNames); }
  static UnknownSpace parse(const std::string& t) {
    return NamedEnum<UnknownSpace, 2>::parse(t, kNames, "map.unknown_space");
  }
};
template <>
struct EnumNames<ZoneAggregation> {
  static constexpr std::array<std::pair<const char*, ZoneAggregation>, 2> kNames{
      {{"nearest", ZoneAggregation::nearest}, {"sum", ZoneAggregation::sum}}};
  static std::string name(ZoneAggregation v) { return NamedEnum<ZoneAggregation, 2>::name(v, kNames); }
  static ZoneAggregation parse(const std::string& t) {
    return NamedEnum<ZoneAggregation, 2>::parse(t, kNames, "objectives.zone_aggregation");
  }
};

}  // namespace arena::python

namespace pybind11::detail {

/// A library enum as its name: a str in Python, parsed by EnumNames (a bad name is a ValueError naming the field).
template <typename E>
struct arena_enum_caster {
  PYBIND11_TYPE_CASTER(E, const_name("str"));
  bool load(handle source, bool) {
    if (!source || !PyUnicode_Check(source.ptr())) return false;
    value = arena::python::EnumNames<E>::parse(source.cast<std::string>());
    return true;
  }
  static handle cast(E source, return_value_policy, handle) {
    return pybind11::str(arena::python::EnumNames<E>::name(source)).release();
  }
};
template <>
struct type_caster<arena::Optimizer> : arena_enum_caster<arena::Optimizer> {};
template <>
struct type_caster<arena::PlannerMethod> : arena_enum_caster<arena::PlannerMethod> {};
template <>
struct type_caster<arena::RopeVariant> : arena_enum_caster<arena::RopeVariant> {};
template <>
struct type_caster<arena::SelectionMethod> : arena_enum_caster<arena::SelectionMethod> {};
template <>
struct type_caster<arena::ConstraintHandling> : arena_enum_caster<arena::ConstraintHandling> {};
template <>
struct type_caster<arena::UnknownSpace> : arena_enum_caster<arena::UnknownSpace> {};
template <>
struct type_caster<arena::ZoneAggregation> : arena_enum_caster<arena::ZoneAggregation> {};

}  // namespace pybind11::detail

namespace arena::python {

/// A struct bound with its fields listed once: each field a read-write attribute, and from the same list a
/// keyword constructor, to_dict(), ==, copy and repr. A new field of the struct is one add() line.
template <typename T>
class BoundStruct {
 public:
  BoundStruct(py::module_& m, const char* name, const char* doc) : cls_(m, name, doc) {}

  template <typename Member>
  BoundStruct& add(const char* name, Member T::*member, const char* doc) {
    cls_.def_readwrite(name, member, doc);
    names_->push_back(name);
    return *this;
  }
  /// A field held in another form in Python (its getter and setter).
  template <typename Getter, typename Setter, typename... Extra>
  BoundStruct& addProperty(const char* name, Getter get, Setter set, const char* doc, const Extra&... extra) {
    cls_.def_property(name, get, set, doc, extra...);
    names_->push_back(name);
    return *this;
  }

  py::class_<T>& finish(const char* python_name) {
    auto names = names_;
    const std::string type = python_name;
    cls_.def(py::init([names, type](const py::kwargs& fields) {
               py::object object = py::cast(T{});
               for (const auto& [key, value] : fields) {
                 const std::string k = py::str(key);
                 if (std::find(names->begin(), names->end(), k) == names->end())
                   throw py::type_error(type + "() got an unexpected keyword argument '" + k + "'");
                 py::setattr(object, key, value);
               }
               return object.cast<T>();
             }),
             ("Default values, or those given by keyword (the fields of " + type + ").").c_str());
    cls_.def(
        "to_dict",
        [names](const py::object& self) {
          py::dict out;
          for (const std::string& n : *names) out[py::str(n)] = self.attr(n.c_str());
          return out;
        },
        "The fields as a dict.");
    cls_.def(
        "__eq__",
        [names](const py::object& self, const py::object& other) {
          if (!py::isinstance(other, self.get_type())) return false;
          for (const std::string& n : *names) {
            const py::object a = self.attr(n.c_str()), b = other.attr(n.c_str());
            // numpy arrays (positions) compare element-wise
            const bool equal = py::isinstance<py::array>(a) || py::isinstance<py::array>(b)
                                   ? py::module_::import("numpy").attr("array_equal")(a, b).cast<bool>()
                                   : a.equal(b);
            if (!equal) return false;
          }
          return true;
        },
        py::is_operator());
    cls_.attr("__hash__") = py::none();
    cls_.def("__copy__", [](const T& self) { return T(self); });
    cls_.def("__deepcopy__", [](const T& self, const py::dict&) { return T(self); }, py::arg("memo"));
    cls_.def("copy", [](const T& self) { return T(self); }, "An independent copy.");
    cls_.def("__repr__", [names, type](const py::object& self) {
      std::string out = type + "(";
      for (std::size_t i = 0; i < names->size(); ++i) {
        py::object value = self.attr((*names)[i].c_str());
        if (py::isinstance<py::array>(value)) value = value.attr("tolist")();
        out += (i ? ", " : "") + (*names)[i] + "=" + std::string(py::repr(value));
      }
      return out + ")";
    });
    return cls_;
  }

  py::class_<T>& cls() { return cls_; }

 private:
  py::class_<T> cls_;
  std::shared_ptr<std::vector<std::string>> names_ = std::make_shared<std::vector<std::string>>();
};

/// Risks from a Risks object, a dict {"wind": 0.8, ...} (risks not named are 0) or the command line's text
/// "wind=0.8,battery=0.3"; validated (ValueError naming the risk).
MissionRisks toRisks(const py::handle& value);
/// Base coefficients from a Coefficients object, a dict or the command line's text; names not given keep their
/// value in `base`.
VotingCoefficients toCoefficients(const py::handle& value, const VotingCoefficients& base);

/// One trajectory as Python sees it: the curve, and what the plan (or the result file) knows of it.
struct TrajectoryView {
  Trajectory trajectory;
  double speed_floor = 0.1;  ///< the time rule's v_floor: the plan's min_speed
  std::optional<std::array<double, 3>> objectives;
  std::optional<TrajectoryMetrics> metrics;
};

/// A selection with the risks and base it was made for.
struct SelectionView {
  Selection selection;
  MissionRisks risks;
  VotingCoefficients base;
};

/// A plan's result, from arena.plan (the library's result, the scenario it was planned on) or from a result file.
struct ResultView {
  std::string status, reason;
  std::vector<std::shared_ptr<TrajectoryView>> front;
  std::vector<VoteCandidate> candidates;  ///< what the selections read of each member
  SelectionView selection;                ///< selection.index is -1 (as size_t max) without a front
  bool has_selection = false;
  std::uint64_t seed = 0;
  int generations_run = 0;
  std::size_t evaluations = 0;
  std::vector<std::pair<std::string, double>> timing_ms;
  std::string source;  ///< the file it was read from; empty for a plan

  // A plan's: what resultJson writes.
  std::shared_ptr<const Scenario> scenario;
  std::shared_ptr<const PlanResult> result;
  PlanRecord record;  ///< its scenario and result point into the two above
  // A file's: its text.
  std::string document;

  /// The result file's JSON text, as `arena plan` writes it (or as it was read).
  std::string json() const;
};

/// The view of a plan, selected with the scenario's rule as `arena plan` selects.
std::shared_ptr<ResultView> viewOfPlan(Scenario scenario, const LoadedEnvironment& loaded, PlanResult result);

void bindSettings(py::module_& m);
void bindPlan(py::module_& m);
void bindSelect(py::module_& m);
void bindPower(py::module_& m);

}  // namespace arena::python
