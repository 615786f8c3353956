// The extension module arena._arena: the library's bindings, which the package `arena` (python/arena) presents.
#include "common.hpp"

namespace {

using namespace arena::python;

/// The library's errors as Python's: bad input ValueError, a missing file FileNotFoundError, anything else
/// RuntimeError, each with the one-line message the command line prints.
void translate(std::exception_ptr error) {
  try {
    if (error) std::rethrow_exception(error);
  } catch (const MissingFile& e) {
    PyErr_SetString(PyExc_FileNotFoundError, e.what());
  } catch (const arena::InvalidInput& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const py::builtin_exception&) {
    throw;  // pybind11's own (TypeError, ...)
  } catch (const py::error_already_set&) {
    throw;  // a Python exception passing through
  } catch (const std::exception& e) {
    PyErr_SetString(PyExc_RuntimeError, e.what());
  }
}

}  // namespace

PYBIND11_MODULE(_arena, m) {
  m.doc() = "arena's library: plan, select, check and evaluate trajectories (docs/python.md).";
  m.attr("__version__") = ARENA_VERSION;
  py::register_exception_translator(&translate);
  bindSettings(m);
  bindPlan(m);
  bindSelect(m);
  bindPower(m);
}
