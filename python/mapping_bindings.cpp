// The structured-light sensor and the elevation map: foothold.scan (the
// straight scan of `foothold scan`), and foothold.Sensor and
// foothold.ElevationMap to take and fuse frames one by one.
#include <pybind11/stl.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "foothold/core/error.hpp"
#include "foothold/mapping/elevation_map.hpp"
#include "foothold/mapping/heightfield_raycaster.hpp"
#include "foothold/mapping/mapping_config.hpp"
#include "foothold/mapping/straight_scan.hpp"
#include "foothold/mapping/structured_light_sensor.hpp"

namespace foothold::python {
namespace {

// JSON has no NaN, and scan's summary file writes null: so does the dict.
py::object number(double value) {
  return std::isfinite(value) ? py::object(py::float_(value)) : py::object(py::none());
}

Map mapFromSnapshot(MapSnapshot&& snapshot) {
  return Map{std::move(snapshot.height), std::move(snapshot.certainty),
             std::move(snapshot.inferred)};
}

py::array_t<double> pointArray(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int k = 0; k < 3; ++k)
      view(static_cast<py::ssize_t>(i), k) = points[i][k];
  }
  return out;
}

py::array_t<double> matrixArray(const Eigen::Isometry3d& pose) {
  py::array_t<double> out({4, 4});
  auto view = out.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c)
      view(r, c) = pose.matrix()(r, c);
  }
  return out;
}

// A trunk pose from (x, y, z, roll, pitch, yaw) [m, rad] or a 4 x 4 matrix.
Eigen::Isometry3d toPose(const py::handle& value) {
  const DoubleArray a = DoubleArray::ensure(value);
  if (!a) PyErr_Clear();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (a && a.ndim() == 2 && a.shape(0) == 4 && a.shape(1) == 4) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c)
        pose.matrix()(r, c) = a.at(r, c);
    }
    return pose;
  }
  if (!a || a.ndim() != 1 || a.size() != 6) {
    throw InputError("pose: expected (x, y, z, roll, pitch, yaw) [m, rad] or a 4 x 4 matrix, got " +
                     std::string(py::str(py::repr(value))));
  }
  pose.translation() = Eigen::Vector3d(a.at(0), a.at(1), a.at(2));
  pose.linear() = (Eigen::AngleAxisd(a.at(5), Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(a.at(4), Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(a.at(3), Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  return pose;
}

/// The sensor model and the generator its noise and artifacts are drawn from.
struct Sensor {
  StructuredLightSensorParams params;
  StructuredLightSensor sensor;
  std::mt19937_64 rng;
  SensorFrame frame;

  Sensor(const StructuredLightSensorParams& p, std::uint64_t seed)
      : params(p), sensor(p), rng(seed) {}
};

StructuredLightSensorParams sensorParams(const py::object& config) {
  return config.is_none() ? StructuredLightSensorParams{} : loadSensorParams(toPath(config));
}

ElevationMapParams mapParams(const StructuredLightSensorParams& sensor, double resolution,
                             const py::object& config, const std::optional<std::string>& filter) {
  ElevationMapParams params;
  params.sensor_noise = sensor.noise;  // the gate must know the sensor's noise
  params.resolution = resolution;
  if (!config.is_none()) params = loadElevationMapParams(toPath(config), params);
  if (filter || config.is_none()) params.filter = parseMapFilter(filter.value_or("cas"));
  return params;
}

struct ScanResult {
  Map map;
  Grid<std::uint8_t> swept;
  py::dict summary;
};

ScanResult scan(const Map& terrain, const py::object& start, const py::object& end,
                double trunk_height, double speed, std::uint64_t seed, const py::object& sensor,
                const py::object& map_config, const std::optional<std::string>& filter,
                double artifact_tolerance) {
  const StructuredLightSensorParams sensor_params = sensorParams(sensor);
  const StructuredLightSensor model(sensor_params);
  const ElevationMapParams params =
      mapParams(sensor_params, terrain.heights.resolution(), map_config, filter);
  StraightScanOptions options = defaultStraightScan(terrain.heights.geometry());
  if (!start.is_none()) options.start = toVector2(start, "start");
  if (!end.is_none()) options.end = toVector2(end, "end");
  options.trunk_height = trunk_height;
  options.speed = speed;
  options.seed = seed;
  options.artifact_tolerance = artifact_tolerance;

  std::optional<StraightScanResult> result;
  {
    py::gil_scoped_release release;
    result = runStraightScan(terrain.heights, model, params, options);
  }
  const StraightScanSummary& s = result->summary;
  py::dict d;
  d["filter"] = std::string(mapFilterName(params.filter));
  d["seed"] = seed;
  d["sensor_config"] =
      sensor.is_none() ? py::object(py::none()) : py::object(py::str(toPath(sensor)));
  d["map_config"] =
      map_config.is_none() ? py::object(py::none()) : py::object(py::str(toPath(map_config)));
  d["start"] = py::make_tuple(options.start.x(), options.start.y());
  d["end"] = py::make_tuple(options.end.x(), options.end.y());
  d["trunk_height_m"] = options.trunk_height;
  d["speed_m_per_s"] = options.speed;
  d["frame_rate_hz"] = sensor_params.frame_rate;
  d["rms_error_m"] = number(s.errors.rms_error);
  d["max_error_m"] = number(s.errors.max_error);
  d["p95_error_m"] = number(s.errors.p95_error);
  d["mean_error_m"] = number(s.errors.mean_error);
  d["known_fraction"] = number(s.known_fraction);
  d["known_cells"] = s.known_cells;
  d["swept_cells"] = s.swept_cells;
  d["artifacts_injected"] = s.artifacts_injected;
  d["artifact_cells"] = s.artifact_cells;
  d["artifacts_surviving"] = s.artifacts_surviving;
  d["artifacts_surviving_unswept"] = s.artifacts_surviving_unswept;
  d["artifact_tolerance_m"] = options.artifact_tolerance;
  d["artifacts_corrected"] = s.artifacts_corrected;
  d["holes_filled"] = s.holes_filled;
  d["frames"] = s.frames;
  d["points"] = s.points;
  d["occluded_points"] = s.occluded;
  return ScanResult{mapFromSnapshot(std::move(result->map)), std::move(result->swept), d};
}

py::dict stats(const IntegrationStats& s) {
  py::dict d;
  d["points_used"] = s.points_used;
  d["points_outside"] = s.points_outside;
  d["cells_touched"] = s.cells_touched;
  d["artifacts_corrected"] = s.artifacts_corrected;
  d["holes_filled"] = s.holes_filled;
  return d;
}

py::tuple pair(const Eigen::Vector2d& v) {
  return py::make_tuple(v.x(), v.y());
}

}  // namespace

void bindMapping(py::module_& m) {
  py::class_<ScanResult>(m, "ScanResult", "What foothold.scan built.")
      .def_readonly("map", &ScanResult::map,
                    "The accumulated elevation map on the terrain's grid (NaN where never "
                    "observed), with its certainty and inferred layers.")
      .def_property_readonly(
          "swept",
          [](py::object self) {
            return gridView(self.cast<ScanResult&>().swept, self).attr("view")("bool");
          },
          "True where a projector ray lit the cell.")
      .def_readonly("summary", &ScanResult::summary,
                    "The numbers `foothold scan` writes to NAME.json: errors against the truth "
                    "[m], known fraction, artifacts, frames, points.");

  m.def("scan", &scan, py::arg("terrain"), py::kw_only(), py::arg("start") = py::none(),
        py::arg("end") = py::none(), py::arg("trunk_height") = StraightScanOptions{}.trunk_height,
        py::arg("speed") = StraightScanOptions{}.speed, py::arg("seed") = 1,
        py::arg("sensor") = py::none(), py::arg("map_config") = py::none(),
        py::arg("filter") = py::none(),
        py::arg("artifact_tolerance") = StraightScanOptions{}.artifact_tolerance,
        "Carries the simulated structured-light sensor in a straight line over the true "
        "terrain (a Map) and fuses every frame into the scrolling elevation map, as "
        "`foothold scan` does. start, end: trunk path (x, y) [m] (default: the terrain's "
        "centre row, 5 cm inside each end); trunk_height: above the terrain's median height "
        "[m]; speed [m/s]; seed: of the sensor noise and artifacts; sensor, map_config: YAML "
        "files (default: the built-in configs/sensor.yaml and configs/elevation_map.yaml); "
        "filter: 'cas' or 'none' (overrides the map config; default cas). Returns a "
        "ScanResult.");

  py::class_<Sensor>(m, "Sensor",
                     "The simulated structured-light sensor (laser stripe and camera) with the "
                     "generator of its noise and artifacts.")
      .def(py::init([](const py::object& config, std::uint64_t seed) {
             return std::make_unique<Sensor>(sensorParams(config), seed);
           }),
           py::arg("config") = py::none(), py::kw_only(), py::arg("seed") = 1,
           "config: sensor YAML file (default: the built-in Ragno sensor, as "
           "configs/sensor.yaml); seed: of the noise and the artifacts.")
      .def_property_readonly(
          "frame_period", [](const Sensor& s) { return s.sensor.framePeriod(); },
          "Time between frames [s].")
      .def(
          "scan",
          [](Sensor& s, const Map& terrain, const py::object& pose) {
            const Eigen::Isometry3d trunk = toPose(pose);
            {
              py::gil_scoped_release release;
              const HeightfieldRaycaster caster(terrain.heights);
              s.sensor.scan(caster, trunk, s.rng, s.frame);
            }
            py::dict d;
            d["points"] = pointArray(s.frame.points);
            py::array_t<bool> artifact(static_cast<py::ssize_t>(s.frame.is_artifact.size()));
            for (std::size_t i = 0; i < s.frame.is_artifact.size(); ++i) {
              artifact.mutable_at(static_cast<py::ssize_t>(i)) = s.frame.is_artifact[i] != 0;
            }
            d["is_artifact"] = artifact;
            d["lit_points"] = pointArray(s.frame.lit_points);
            d["camera_position"] =
                py::make_tuple(s.frame.camera_position.x(), s.frame.camera_position.y(),
                               s.frame.camera_position.z());
            d["projector_pose"] = matrixArray(s.frame.projector_pose);
            d["occluded"] = s.frame.occluded;
            d["out_of_range"] = s.frame.out_of_range;
            d["artifacts"] = s.frame.artifacts;
            return d;
          },
          py::arg("terrain"), py::arg("pose"),
          "One frame over the true terrain (a Map) from trunk pose (x, y, z, roll, pitch, yaw) "
          "[m, rad] or a 4 x 4 trunk-to-world matrix: a dict with points (n x 3, world [m]), "
          "camera_position, and, for evaluation only, is_artifact, lit_points, occluded, "
          "out_of_range, artifacts.");

  py::class_<ElevationMap>(m, "ElevationMap",
                           "The robot-centred elevation map with its certainty grid and the CAS "
                           "filter; it scrolls with the robot (move_to).")
      .def(py::init([](const py::object& size, double resolution, const py::object& centre,
                       const py::object& lattice_anchor, const std::optional<std::string>& filter,
                       const py::object& config, const Sensor* sensor) {
             ElevationMapParams params =
                 mapParams(sensor ? sensor->params : StructuredLightSensorParams{}, resolution,
                           config, filter);
             if (!size.is_none()) params.size = toVector2(size, "size");
             return std::make_unique<ElevationMap>(params, toVector2(centre, "centre"),
                                                   toVector2(lattice_anchor, "lattice_anchor"));
           }),
           py::kw_only(), py::arg("size") = py::none(), py::arg("resolution") = 0.005,
           py::arg("centre") = py::make_tuple(0.0, 0.0),
           py::arg("lattice_anchor") = py::make_tuple(0.0, 0.0), py::arg("filter") = py::none(),
           py::arg("config") = py::none(), py::arg("sensor") = py::none(),
           "size: window (W, H) [m] (default 1 x 1, or the config's); resolution: cell side "
           "[m]; centre: window centre (x, y) [m]; lattice_anchor: a cell centre of the world "
           "lattice [m]; filter: 'cas' or 'none'; config: elevation-map YAML; sensor: the Sensor "
           "feeding the map (its noise sizes the consistency gate).")
      .def(
          "integrate",
          [](ElevationMap& map, const py::object& points, const py::object& sensor_origin) {
            const DoubleArray a = DoubleArray::ensure(points);
            if (!a || a.ndim() != 2 || a.shape(1) != 3) {
              PyErr_Clear();
              throw InputError("points: expected an n x 3 array of world points [m]");
            }
            std::vector<Eigen::Vector3d> p(static_cast<std::size_t>(a.shape(0)));
            for (py::ssize_t i = 0; i < a.shape(0); ++i) {
              p[static_cast<std::size_t>(i)] = {a.at(i, 0), a.at(i, 1), a.at(i, 2)};
            }
            const Eigen::Vector3d origin = toVector3(sensor_origin, "sensor_origin");
            IntegrationStats s;
            {
              py::gil_scoped_release release;
              s = map.integrate(p, origin);
            }
            return stats(s);
          },
          py::arg("points"), py::arg("sensor_origin"),
          "Fuses one frame: points (n x 3, world [m]) measured from the camera at "
          "sensor_origin (x, y, z) [m]. Returns the frame's statistics.")
      .def(
          "move_to",
          [](ElevationMap& map, const py::object& centre) {
            return map.moveTo(toVector2(centre, "centre"));
          },
          py::arg("centre"), "Scrolls the window to centre (x, y) [m]; True when it moved.")
      .def(
          "snapshot",
          [](const ElevationMap& map, const Map* like) {
            return mapFromSnapshot(like ? map.snapshot(like->heights.geometry()) : map.snapshot());
          },
          py::arg("like") = py::none(),
          "The map as a foothold.Map with certainty and inferred layers, on the window's grid "
          "or on the grid of the Map `like`.")
      .def_property_readonly("centre", [](const ElevationMap& map) { return pair(map.centre()); })
      .def_property_readonly("totals", [](const ElevationMap& map) { return stats(map.totals()); })
      .def("clear", &ElevationMap::clear, "Forgets every cell.");
}

}  // namespace foothold::python
