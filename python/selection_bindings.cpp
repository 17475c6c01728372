// foothold.Selector: one foothold planner (learned, or a baseline) and the
// workspace it reuses, so that repeated choose() calls allocate nothing in
// the library; and foothold.Choice, the answer with the window's score table.
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "foothold/core/error.hpp"
#include "foothold/grid/certainty_grid.hpp"
#include "foothold/harness/walk_run.hpp"
#include "foothold/learning/decision_surface.hpp"
#include "foothold/learning/slip_model.hpp"
#include "foothold/selection/baseline_planners.hpp"
#include "foothold/selection/exclusion_reason.hpp"
#include "foothold/selection/slip_model_planner.hpp"
#include "foothold/selection/surface_planner.hpp"

namespace foothold::python {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint8_t kLastReason = static_cast<std::uint8_t>(ExclusionReason::kNotNominal);

/// The window's tables of one answer: read from the selector's workspace
/// while it still holds them, copied out only when the selector is about to
/// overwrite them (its next call) and the answer is still referenced.
class Tables {
 public:
  explicit Tables(const SelectionWorkspace& workspace) : live_(&workspace) {}

  /// Copies the tables out of the workspace, which is about to change.
  void detach() {
    if (live_ == nullptr) return;
    const std::size_t n = live_->q.size();
    values_.resize(6 * n);
    double* out = values_.data();
    for (const std::vector<double>* v : columns(*live_)) {
      std::copy_n(v->data(), n, out);
      out += n;
    }
    exclusion_.assign(live_->exclusion.begin(), live_->exclusion.end());
    live_ = nullptr;
  }

  /// Table k (0: q, 1: z, 2..5: K1..K4), window² values.
  [[nodiscard]] const double* table(std::size_t k) const noexcept {
    if (live_ != nullptr) return columns(*live_)[k]->data();
    return values_.data() + k * exclusion_.size();
  }
  [[nodiscard]] ExclusionReason exclusion(std::size_t i) const noexcept {
    return live_ != nullptr ? live_->exclusion[i] : exclusion_[i];
  }

 private:
  static std::array<const std::vector<double>*, 6> columns(const SelectionWorkspace& w) noexcept {
    return {&w.q, &w.features.z, &w.features.k1, &w.features.k2, &w.features.k3, &w.features.k4};
  }

  const SelectionWorkspace* live_;
  std::vector<double> values_;
  std::vector<ExclusionReason> exclusion_;
};

struct Selector {
  std::unique_ptr<FootholdPlanner> planner;
  SelectionWorkspace workspace;
  CertaintyGrid certainty;       // a certainty array given per call, copied here
  std::shared_ptr<Tables> last;  // the tables of the last answer

  Selector() = default;
  Selector(const Selector&) = delete;
  Selector& operator=(const Selector&) = delete;
  ~Selector() {
    if (last) last->detach();
  }
};

/// One answer; numpy arrays of its tables are made only when asked for.
struct Choice {
  FootholdChoice choice;
  CellIndex first;
  int window = 0;
  std::shared_ptr<const Tables> tables;

  [[nodiscard]] std::size_t cells() const noexcept {
    return static_cast<std::size_t>(window) * static_cast<std::size_t>(window);
  }
  [[nodiscard]] py::array_t<double> table(std::size_t k) const {
    py::array_t<double> out({window, window});
    std::copy_n(tables->table(k), cells(), out.mutable_data());
    return out;
  }
  [[nodiscard]] std::uint8_t exclusionCode(std::size_t i) const noexcept {
    return static_cast<std::uint8_t>(tables->exclusion(i));
  }
};

LearnedPlannerParams selectorParams(int window, double k, double q_max, const CertaintyParams& c) {
  LearnedPlannerParams p;
  p.window = window;
  p.k = k;
  p.q_max = q_max;
  p.certainty = c;
  return p;
}

std::unique_ptr<FootholdPlanner> makePlanner(const py::object& planner, int window,
                                             std::optional<double> k, double q_max,
                                             const CertaintyParams& certainty, std::uint64_t seed) {
  PlannerSpec spec = plannerSpec(planner);
  spec.nominal_window = window;
  spec.random.window = window;
  spec.random.certainty = certainty;
  spec.heuristic.window = window;
  spec.heuristic.certainty = certainty;
  // Without k, the model's own (chosen by walking when it was trained), else 8.
  spec.selector = selectorParams(window, k.value_or(spec.selector.k), q_max, certainty);
  return foothold::makePlanner(spec, seed);
}

Choice choose(Selector& s, const Map& map, const py::object& nominal, const py::object& foot_dir,
              const py::object& certainty) {
  const CertaintyGrid* certainty_grid = nullptr;
  const Grid<std::uint8_t>* inferred = nullptr;
  if (certainty.is_none()) {
    // The map's own layers, when it has them (a map from the sensor).
    if (map.certainty) certainty_grid = &*map.certainty;
    if (map.inferred) inferred = &*map.inferred;
  } else if (!(PyBool_Check(certainty.ptr()) && certainty.ptr() == Py_False)) {
    const DoubleArray a = DoubleArray::ensure(certainty);
    if (!a || a.ndim() != 2 || a.shape(0) != map.heights.rows() ||
        a.shape(1) != map.heights.cols()) {
      PyErr_Clear();
      throw InputError("certainty: expected a 2-D array of the map's shape (" +
                       std::to_string(map.heights.rows()) + " x " +
                       std::to_string(map.heights.cols()) + ")");
    }
    if (!s.certainty.geometry().sameAs(map.heights.geometry())) {
      s.certainty = CertaintyGrid(map.heights.geometry());
    }
    assignCertainty({a.data(), s.certainty.values().size()}, s.certainty, "certainty");
    certainty_grid = &s.certainty;
  }
  const FootholdQuery query{.map = map.heights,
                            .nominal_xy = toVector2(nominal, "nominal"),
                            .foot_direction = toVector3(foot_dir, "foot_dir"),
                            .certainty = certainty_grid,
                            .inferred = inferred};
  // An earlier answer still in use keeps its tables; one nobody holds any
  // more is reused, so a call allocates only the answer itself.
  if (s.last && s.last.use_count() > 1) {
    s.last->detach();
    s.last.reset();
  }
  if (!s.last) s.last = std::make_shared<Tables>(s.workspace);
  Choice out;
  out.choice = s.planner->choose(query, s.workspace);
  out.first = s.workspace.features.first;
  out.window = s.workspace.size();
  out.tables = s.last;
  return out;
}

std::vector<std::string> reasonNames() {
  std::vector<std::string> names;
  for (std::uint8_t r = 0; r <= kLastReason; ++r) {
    names.emplace_back(exclusionName(static_cast<ExclusionReason>(r)));
  }
  return names;
}

}  // namespace

void bindSelection(py::module_& m) {
  m.attr("EXCLUSION_REASONS") = reasonNames();

  py::class_<Choice>(m, "Choice",
                     "What a Selector chose, and its assessment of every cell of the window "
                     "(W x W arrays; entry [r, c] is map cell (window_rows[r], window_cols[c])).")
      .def_property_readonly(
          "found", [](const Choice& c) { return c.choice.found; },
          "False when no cell of the window is acceptable.")
      .def_property_readonly(
          "cell",
          [](const Choice& c) -> py::object {
            if (!c.choice.found) return py::none();
            return py::make_tuple(c.choice.cell.row, c.choice.cell.col);
          },
          "Chosen map cell (row, col), or None.")
      .def_property_readonly(
          "position",
          [](const Choice& c) -> py::object {
            if (!c.choice.found) return py::none();
            const Eigen::Vector3d& p = c.choice.position;
            return py::make_tuple(p.x(), p.y(), p.z());
          },
          "Chosen cell's centre x, y and height z [m], or None.")
      .def_property_readonly(
          "q", [](const Choice& c) { return c.choice.found ? c.choice.q : kNaN; },
          "Score of the chosen cell (Q = P + k K4 for learned, K4 for "
          "heuristic, NaN for nominal and random).")
      .def_property_readonly("acceptable_cells",
                             [](const Choice& c) { return c.choice.acceptable_cells; })
      .def_readonly("window", &Choice::window, "Cells per side of the window.")
      .def_property_readonly(
          "window_index",
          [](const Choice& c) -> py::object {
            if (!c.choice.found) return py::none();
            return py::make_tuple(c.choice.window_index / c.window,
                                  c.choice.window_index % c.window);
          },
          "(r, c) of the chosen cell in the window's tables, or None.")
      .def_property_readonly(
          "window_rows",
          [](const Choice& c) {
            py::array_t<int> rows(c.window);
            for (int r = 0; r < c.window; ++r)
              rows.mutable_at(r) = c.first.row + r;
            return rows;
          },
          "Map row of each window row (may lie off the map).")
      .def_property_readonly(
          "window_cols",
          [](const Choice& c) {
            py::array_t<int> cols(c.window);
            for (int k = 0; k < c.window; ++k)
              cols.mutable_at(k) = c.first.col + k;
            return cols;
          },
          "Map column of each window column (may lie off the map).")
      .def_property_readonly(
          "q_table", [](const Choice& c) { return c.table(0); },
          "The planner's score of each cell (NaN where it has none).")
      .def_property_readonly(
          "features",
          [](const Choice& c) {
            py::dict d;
            d["z"] = c.table(1);
            d["K1"] = c.table(2);
            d["K2"] = c.table(3);
            d["K3"] = c.table(4);
            d["K4"] = c.table(5);
            return d;
          },
          "Height z and K1..K4 of each window cell (NaN off the map).")
      .def_property_readonly(
          "exclusion_codes",
          [](const Choice& c) {
            py::array_t<std::uint8_t> out({c.window, c.window});
            std::uint8_t* p = out.mutable_data();
            for (std::size_t i = 0; i < c.cells(); ++i)
              p[i] = c.exclusionCode(i);
            return out;
          },
          "Index into foothold.EXCLUSION_REASONS of each cell's first failed test.")
      .def_property_readonly(
          "exclusion",
          [](const Choice& c) {
            py::list rows;
            for (int r = 0; r < c.window; ++r) {
              py::list row;
              for (int k = 0; k < c.window; ++k) {
                row.append(std::string(exclusionName(
                    c.tables->exclusion(static_cast<std::size_t>(r * c.window + k)))));
              }
              rows.append(row);
            }
            return py::module_::import("numpy").attr("array")(rows);
          },
          "Each cell's first failed test by name ('none' where acceptable), as `foothold "
          "score` writes it.")
      .def("__repr__", [](const Choice& c) {
        if (!c.choice.found) return std::string("<foothold.Choice: no acceptable cell>");
        return "<foothold.Choice cell (" + std::to_string(c.choice.cell.row) + ", " +
               std::to_string(c.choice.cell.col) + "), q " +
               std::string(py::str(py::float_(c.choice.q))) + ", " +
               std::to_string(c.choice.acceptable_cells) + " of " + std::to_string(c.cells()) +
               " cells acceptable>";
      });

  const LearnedPlannerParams defaults;
  py::class_<Selector>(m, "Selector",
                       "A foothold planner and its reusable workspace: Q = P + k K4 over the W x W "
                       "window around the nominal foothold for the learned planners, or a "
                       "baseline (docs/selection.md). One Selector serves one caller at a time.")
      .def(py::init([](const py::object& planner, int window, std::optional<double> k, double q_max,
                       double min_certainty, bool use_certainty, bool exclude_inferred,
                       std::uint64_t seed) {
             CertaintyParams certainty;
             certainty.enabled = use_certainty;
             certainty.min_certainty = min_certainty;
             certainty.exclude_inferred = exclude_inferred;
             auto s = std::make_unique<Selector>();
             s->planner = makePlanner(planner, window, k, q_max, certainty, seed);
             s->workspace.resize(s->planner->windowSize());
             return s;
           }),
           py::arg("planner") = "learned", py::kw_only(), py::arg("window") = defaults.window,
           py::arg("k") = py::none(), py::arg("q_max") = defaults.q_max,
           py::arg("min_certainty") = defaults.certainty.min_certainty,
           py::arg("use_certainty") = defaults.certainty.enabled,
           py::arg("exclude_inferred") = defaults.certainty.exclude_inferred, py::arg("seed") = 1,
           "planner: 'nominal', 'random', 'heuristic', 'learned' (the shipped model: "
           "$FOOTHOLD_MODEL or models/learned.json), the path of a decision-surface or "
           "slip-model .json file, or a Surface or SlipModel. window: cells per side (odd); k: "
           "weight of K4 in Q [1/m] (default: the model's, chosen by walking when it was "
           "trained, else 8); q_max: exclude cells with Q above it; min_certainty, "
           "use_certainty, exclude_inferred: how a map's certainty and inferred layers are "
           "used; seed: of the random planner.")
      .def("choose", &choose, py::arg("map"), py::arg("nominal"),
           py::arg("foot_dir") = py::make_tuple(0.0, 0.0, -1.0), py::arg("certainty") = py::none(),
           "Chooses a foothold in the window around nominal (x, y) [m] of `map` for the foot "
           "motion foot_dir (fx, fy, fz) (for K3). certainty: None uses the map's certainty "
           "and inferred layers when it has them, False ignores them, or an array of the map's "
           "shape. Returns a Choice.")
      .def(
          "_choose_loop",
          [](Selector& s, const Map& map, const py::handle& nominals, const py::handle& foot_dir,
             int calls) {
            // The library's cost of the same calls without Python, for
            // bench/python_choose_bench.py: the difference is the binding's.
            const DoubleArray a = DoubleArray::ensure(nominals);
            if (!a || a.ndim() != 2 || a.shape(1) != 2 || a.shape(0) == 0) {
              PyErr_Clear();
              throw InputError("nominals: expected an n x 2 array of (x, y) [m]");
            }
            std::vector<Eigen::Vector2d> targets;
            for (py::ssize_t i = 0; i < a.shape(0); ++i)
              targets.emplace_back(a.at(i, 0), a.at(i, 1));
            const Eigen::Vector3d f = toVector3(foot_dir, "foot_dir");
            if (s.last && s.last.use_count() > 1) s.last->detach();
            s.last.reset();
            int found = 0;
            const auto start = std::chrono::steady_clock::now();
            for (int i = 0; i < calls; ++i) {
              const FootholdQuery query{
                  .map = map.heights,
                  .nominal_xy = targets[static_cast<std::size_t>(i) % targets.size()],
                  .foot_direction = f};
              found += s.planner->choose(query, s.workspace).found ? 1 : 0;
            }
            const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
            return py::make_tuple(elapsed.count(), found);
          },
          py::arg("map"), py::arg("nominals"), py::arg("foot_dir"), py::arg("calls"))
      .def_property_readonly("name",
                             [](const Selector& s) { return std::string(s.planner->name()); })
      .def_property_readonly("window", [](const Selector& s) { return s.planner->windowSize(); })
      .def("__repr__", [](const Selector& s) {
        return "<foothold.Selector " + std::string(s.planner->name()) + ", window " +
               std::to_string(s.planner->windowSize()) + ">";
      });
}

}  // namespace foothold::python
