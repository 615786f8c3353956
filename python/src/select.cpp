// Selection from Python: vote (re-selecting from a front, as `arena vote`) and coefficients (the weights of a rule).
#include "common.hpp"

namespace arena::python {

namespace {

SelectionView voteOn(const ResultView& result, const py::object& risks, const py::object& base,
                     const py::object& selection) {
  if (result.candidates.empty())
    throw InvalidInput((result.source.empty() ? std::string("result") : result.source) +
                       ": pareto: empty, there is nothing to vote on");
  // As runVote of apps/plan_command.cpp: the result's risks, base and rule unless given.
  SelectionView out;
  out.risks = risks.is_none() ? result.selection.risks : toRisks(risks);
  out.base = base.is_none() ? result.selection.base : toCoefficients(base, result.selection.base);
  out.selection.method = selection.is_none() ? result.selection.selection.method : selection.cast<SelectionMethod>();
  out.selection.index = selectMember(out.selection.method, result.candidates, out.risks, out.base,
                                     &out.selection.coefficients, &out.selection.scores);
  return out;
}

}  // namespace

void bindSelect(py::module_& m) {
  m.def("vote", &voteOn, py::arg("result"), py::arg("risks") = py::none(), py::arg("base") = py::none(),
        py::arg("selection") = py::none(),
        R"doc(Re-selects from a result's front without optimising again, as `arena vote` does.

risks: Risks, a dict {"wind": 0.8, "battery": 0.3} or the command line's text "wind=0.8,battery=0.3" (risks
not named are 0); None for the result's. base: Coefficients, a dict or "time=0.2,safety=0.5,energy=0.3" (names
not given keep the result's); None for the result's. selection: "arena" or "paper"; None for the result's rule.
Returns a Selection; PlanResult.save(path, selection) writes the result with it, as `arena vote -o`.)doc");

  m.def(
      "coefficients",
      [](const py::object& risks, const py::object& base, SelectionMethod selection) {
        const VotingCoefficients b = base.is_none() ? VotingCoefficients{} : toCoefficients(base, VotingCoefficients{});
        return selectionCoefficients(selection, toRisks(risks), b);
      },
      py::arg("risks"), py::arg("base") = py::none(), py::arg("selection") = SelectionMethod::arena,
      "The selection weights of a rule for these risks (`arena risks`' coefficients): \"arena\" (arenaCoefficients, "
      "with the clearance weight) or \"paper\" (eq. coefficient_adjustment_functions). base: None for equal thirds.");
}

}  // namespace arena::python
