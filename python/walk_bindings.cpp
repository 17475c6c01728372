// foothold._walk: one simulated walk (runWalk, as `foothold walk` runs it).
// The summary is the very text writeWalkResults puts in summary.json, so a
// walk from Python and one from the command line report the same keys; the
// pure-Python layer (foothold/__init__.py) turns the tables into structured
// numpy arrays.
#include <pybind11/stl.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "foothold/control/gait_params.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/text_file.hpp"
#include "foothold/grid/map_io.hpp"
#include "foothold/harness/walk_run.hpp"
#include "foothold/learning/decision_surface.hpp"
#include "foothold/learning/slip_model.hpp"
#include "foothold/robot/hexapod_yaml.hpp"
#include "foothold/robot/leg_id.hpp"
#include "foothold/sim/simulation_yaml.hpp"
#include "foothold/terrain/terrain_family.hpp"
#include "foothold/terrain/terrain_generator.hpp"
#include "foothold/terrain/terrain_kind.hpp"

namespace foothold::python {
namespace {

struct Walk {
  WalkSetup setup;
  WalkResult result;
  std::string summary_json;
};

/// A private directory that is removed with everything in it.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "foothold-walk-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("cannot create a temporary directory from " + pattern);
    }
    path_ = pattern;
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
};

// summary.json as writeWalkResults writes it; the trajectory is set aside
// meanwhile, so that only the small tables are written.
std::string summaryJson(Walk& w) {
  std::vector<TrajectorySample> trajectory = std::move(w.result.trajectory);
  w.result.trajectory.clear();
  const TemporaryDirectory dir;
  try {
    writeWalkResults(w.result, w.setup, dir.path());
  } catch (...) {
    w.result.trajectory = std::move(trajectory);
    throw;
  }
  w.result.trajectory = std::move(trajectory);
  return readTextFile(dir.path() / "summary.json", "walk summary");
}

std::unique_ptr<Walk> walk(const py::object& terrain, const std::optional<std::string>& kind,
                           const std::optional<std::string>& family, std::uint64_t terrain_seed,
                           const py::object& planner, const std::optional<std::string>& path,
                           std::optional<std::uint64_t> seed, const std::string& map_source,
                           double approach_scan, const std::optional<std::string>& select_at,
                           const py::object& robot, const py::object& gait, const py::object& sim,
                           const py::object& start, bool record_trajectory) {
  const int sources = (terrain.is_none() ? 0 : 1) + (kind ? 1 : 0) + (family ? 1 : 0);
  if (sources == 0) throw InputError("walk: give terrain (a Map or a file), kind or family");
  if (sources > 1) throw InputError("walk: terrain, kind and family exclude each other");
  auto w = std::make_unique<Walk>();
  WalkSetup& setup = w->setup;
  if (!robot.is_none()) setup.model = loadHexapodModel(toPath(robot));
  if (!gait.is_none()) setup.gait = loadGaitParams(toPath(gait));
  if (!sim.is_none()) setup.sim = loadSimulationParams(toPath(sim));
  if (select_at) setup.gait.select_at = parseFootholdTiming(*select_at);
  setup.path = parseWalkPath(path.value_or("forward 0.5"));
  setup.planner = plannerSpec(planner);
  setup.map_source = parseMapSource(map_source);
  setup.approach_scan = approach_scan;
  setup.seed = seed;
  setup.record_trajectory = record_trajectory;
  if (!start.is_none()) {
    const Eigen::Vector3d s = toVector3(start, "start");
    setup.start = Eigen::Vector3d(s.x(), s.y(), s.z() * std::numbers::pi / 180.0);
  }
  if (!terrain.is_none()) {
    setup.terrain = py::isinstance<Map>(terrain) ? terrain.cast<const Map&>().heights
                                                 : loadHeightGrid(toPath(terrain));
  } else if (family) {
    // A scene of the terrain-family benchmark: its start and path unless given.
    FamilyScene scene = generateFamilyScene(parseTerrainFamily(*family), terrain_seed);
    setup.terrain = std::move(scene.heights);
    if (!setup.start) setup.start = scene.start;
    if (!path) setup.path = parseWalkPath(scene.path);
  } else {
    TerrainRequest request;
    request.kind = parseTerrainKind(*kind);
    request.seed = terrain_seed;
    setup.terrain = generateTerrain(request);
  }
  {
    py::gil_scoped_release release;
    w->result = runWalk(setup);
    w->summary_json = summaryJson(*w);
  }
  return w;
}

std::vector<std::string> trajectoryColumns() {
  std::vector<std::string> names{"time", "x", "y", "z", "roll", "pitch", "yaw"};
  for (int l = 0; l < kLegCount; ++l) {
    const std::string n(legName(l));
    for (const char* suffix : {"_x", "_y", "_z", "_contact"})
      names.push_back(n + suffix);
  }
  return names;
}

py::array_t<double> trajectoryTable(const WalkResult& r) {
  const auto columns = static_cast<py::ssize_t>(7 + 4 * kLegCount);
  py::array_t<double> out({static_cast<py::ssize_t>(r.trajectory.size()), columns});
  double* p = out.mutable_data();
  for (const TrajectorySample& s : r.trajectory) {
    for (double v :
         {s.time, s.position.x(), s.position.y(), s.position.z(), s.roll, s.pitch, s.yaw}) {
      *p++ = v;
    }
    for (int l = 0; l < kLegCount; ++l) {
      const auto ls = static_cast<std::size_t>(l);
      for (int k = 0; k < 3; ++k)
        *p++ = s.feet[ls][k];
      *p++ = s.contact[ls] ? 1.0 : 0.0;
    }
  }
  return out;
}

std::vector<std::string> stanceColumns() {
  return {"leg",
          "start_time",
          "end_time",
          "K1",
          "K2",
          "K3",
          "K4",
          "Q",
          "searched",
          "achievable",
          "ground_contact",
          "target_x",
          "target_y",
          "target_z",
          "slip_distance",
          "sliding_distance",
          "intended_motion",
          "slip"};
}

py::array_t<double> stanceTable(const WalkResult& r) {
  const auto columns = static_cast<py::ssize_t>(stanceColumns().size());
  py::array_t<double> out({static_cast<py::ssize_t>(r.stances.size()), columns});
  double* p = out.mutable_data();
  for (const StanceRecord& s : r.stances) {
    for (double v :
         {static_cast<double>(s.leg), s.start_time, s.end_time, s.coefficients.k1,
          s.coefficients.k2, s.coefficients.k3, s.coefficients.k4, s.q, s.searched ? 1.0 : 0.0,
          s.achievable ? 1.0 : 0.0, s.ground_contact ? 1.0 : 0.0, s.target.x(), s.target.y(),
          s.target.z(), s.slip_distance, s.sliding_distance, s.intended_motion, s.slip}) {
      *p++ = v;
    }
  }
  return out;
}

std::vector<std::string> legNames() {
  std::vector<std::string> names;
  for (int l = 0; l < kLegCount; ++l)
    names.emplace_back(legName(l));
  return names;
}

}  // namespace

void bindWalk(py::module_& m) {
  py::class_<Walk>(m, "_Walk")
      .def_readonly("summary_json", &Walk::summary_json)
      .def_property_readonly("trajectory_table",
                             [](const Walk& w) { return trajectoryTable(w.result); })
      .def_property_readonly("stance_table", [](const Walk& w) { return stanceTable(w.result); })
      .def(
          "write",
          [](Walk& w, const py::object& dir) {
            const std::filesystem::path path = toPath(dir);
            std::error_code ec;
            std::filesystem::create_directories(path, ec);
            if (ec || !std::filesystem::is_directory(path)) {
              throw InputError("write: cannot create directory '" + path.string() + "'");
            }
            py::gil_scoped_release release;
            writeWalkResults(w.result, w.setup, path);
          },
          py::arg("dir"));
  m.attr("_TRAJECTORY_COLUMNS") = trajectoryColumns();
  m.attr("_STANCE_COLUMNS") = stanceColumns();
  m.attr("LEG_NAMES") = legNames();
  m.def("_walk", &walk, py::arg("terrain"), py::arg("kind"), py::arg("family"),
        py::arg("terrain_seed"), py::arg("planner"), py::arg("path"), py::arg("seed"),
        py::arg("map_source"), py::arg("approach_scan"), py::arg("select_at"), py::arg("robot"),
        py::arg("gait"), py::arg("sim"), py::arg("start"), py::arg("record_trajectory"));
}

}  // namespace foothold::python
