// The extension module foothold._foothold: the exceptions and the shared
// conversions; each binding file adds one part of the library.
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "bindings.hpp"
#include "foothold/control/standing_pose.hpp"
#include "foothold/core/error.hpp"
#include "foothold/harness/walk_run.hpp"

namespace foothold::python {
namespace {

template <int size>
Eigen::Matrix<double, size, 1> toVector(const py::handle& value, const char* what) {
  const auto fail = [&] {
    return InputError(std::string(what) + ": expected a sequence of " + std::to_string(size) +
                      " finite numbers, got " + std::string(py::str(py::repr(value))));
  };
  Eigen::Matrix<double, size, 1> v;
  // Tuples and lists are read directly: a selector is called per step, and
  // going through a numpy array would cost more than the call itself.
  if (PyTuple_Check(value.ptr()) || PyList_Check(value.ptr())) {
    if (PySequence_Fast_GET_SIZE(value.ptr()) != size) throw fail();
    PyObject** items = PySequence_Fast_ITEMS(value.ptr());
    for (int i = 0; i < size; ++i) {
      v[i] = PyFloat_AsDouble(items[i]);
      if (v[i] == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        throw fail();
      }
      if (!std::isfinite(v[i])) throw fail();
    }
    return v;
  }
  if (!py::isinstance<py::sequence>(value) && !py::isinstance<py::array>(value)) throw fail();
  const DoubleArray array = DoubleArray::ensure(value);
  if (!array || array.ndim() != 1 || array.size() != size) {
    PyErr_Clear();
    throw fail();
  }
  for (int i = 0; i < size; ++i) {
    v[i] = array.at(i);
    if (!std::isfinite(v[i])) throw fail();
  }
  return v;
}

}  // namespace

HeightGrid gridFromArray(const py::handle& array, double resolution, const Eigen::Vector2d& origin,
                         const char* what) {
  const DoubleArray a = DoubleArray::ensure(array);
  if (!a) {
    PyErr_Clear();
    throw InputError(std::string(what) + ": expected a 2-D array of numbers");
  }
  if (a.ndim() != 2) {
    throw InputError(std::string(what) +
                     ": expected a 2-D array (rows along y, columns along x), "
                     "got " +
                     std::to_string(a.ndim()) + " dimensions");
  }
  GridGeometry g;
  g.rows = static_cast<int>(a.shape(0));
  g.cols = static_cast<int>(a.shape(1));
  g.resolution = resolution;
  g.origin = origin;
  if (static_cast<std::size_t>(a.size()) > kMaxGridCells) {
    throw InputError(std::string(what) + ": " + std::to_string(a.size()) +
                     " cells, more than the " + std::to_string(kMaxGridCells) + " a grid may have");
  }
  HeightGrid grid(g);
  std::copy(a.data(), a.data() + a.size(), grid.values().begin());
  // As the map files: NaN is an unknown cell, an infinite value no height.
  for (std::size_t k = 0; k < grid.values().size(); ++k) {
    if (std::isinf(grid.values()[k])) {
      throw InputError(std::string(what) + ": cell (" + std::to_string(k / g.cols) + ", " +
                       std::to_string(k % g.cols) + ") is " +
                       (grid.values()[k] > 0 ? "inf" : "-inf") +
                       ", not a number in metres (NaN marks an unknown cell)");
    }
  }
  return grid;
}

Eigen::Vector2d toVector2(const py::handle& value, const char* what) {
  return toVector<2>(value, what);
}

Eigen::Vector3d toVector3(const py::handle& value, const char* what) {
  return toVector<3>(value, what);
}

std::string toPath(const py::handle& value) {
  return py::str(py::module_::import("os").attr("fspath")(value));
}

PlannerSpec plannerSpec(const py::object& planner) {
  PlannerSpec spec;
  if (py::isinstance<DecisionSurface>(planner)) {
    spec.kind = PlannerSpec::Kind::kLearned;
    spec.surface = planner.cast<std::shared_ptr<DecisionSurface>>();
    return spec;
  }
  if (py::isinstance<SlipModel>(planner)) {
    spec.kind = PlannerSpec::Kind::kLearned;
    spec.model = planner.cast<std::shared_ptr<SlipModel>>();
    applyModelSelection(spec);
    return spec;
  }
  return parsePlannerSpec(toPath(planner));
}

}  // namespace foothold::python

PYBIND11_MODULE(_foothold, m) {
  namespace py = pybind11;
  using namespace foothold::python;
  m.doc() =
      "foothold: learned, map-based foothold selection for walking robots (the extension "
      "module; import foothold).";
  m.attr("__version__") = FOOTHOLD_VERSION;
  // InputError is a ValueError (bad input), SimulationError a RuntimeError.
  // Translators are tried newest first, so StartPoseError, an InputError,
  // registered after it, is raised as itself.
  const auto input_error =
      py::register_exception<foothold::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<foothold::StartPoseError>(m, "StartPoseError", input_error.ptr());
  py::register_exception<foothold::SimulationError>(m, "SimulationError", PyExc_RuntimeError);
  bindMap(m);
  bindTerrain(m);
  bindFeatures(m);
  bindMapping(m);
  bindLearning(m);
  bindSelection(m);
  bindWalk(m);
}
