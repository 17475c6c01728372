#include "foothold/experiments/rocky_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <utility>

#include "foothold/core/angles.hpp"
#include "foothold/core/atomic_file.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/directories.hpp"
#include "foothold/core/error.hpp"
#include "foothold/experiments/fig7_pipeline.hpp"
#include "foothold/grid/map_io.hpp"
#include "foothold/harness/experiment_seeds.hpp"
#include "foothold/harness/parallel_trials.hpp"
#include "foothold/harness/result_json.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold {
namespace {

using result_json::numberOrNull;

double highestFoothold(const WalkResult& r) {
  double highest = 0.0;
  for (const StanceRecord& s : r.stances) {
    if (s.searched && s.ground_contact && std::isfinite(s.target.z())) {
      highest = std::max(highest, s.target.z());
    }
  }
  return highest;
}

nlohmann::json runJson(const RockyRun& run) {
  const WalkResult& r = run.result;
  return {{"planner", r.planner},
          {"fell", r.fell},
          {"fall_time_s", numberOrNull(r.fall_time)},
          {"completed", r.completed},
          {"end", r.completed ? "completed"
                              : (r.timed_out ? "timed out" : std::string(toString(r.status)))},
          {"final_heading_deg", r.final_heading * kDegreesPerRadian},
          {"commanded_heading_deg", r.commanded_heading * kDegreesPerRadian},
          {"heading_error_deg", r.heading_error * kDegreesPerRadian},
          {"max_orientation_error_deg", r.max_orientation_error * kDegreesPerRadian},
          {"highest_foothold_m", run.highest_foothold},
          {"distance_m", r.distance},
          {"mean_slip", numberOrNull(r.mean_slip)},
          {"total_slip", r.total_slip},
          {"steps_not_achievable", r.steps_not_achievable},
          {"sim_time_s", r.sim_time},
          {"seed", r.seed}};
}

}  // namespace

ScenarioSurface learnScenarioSurface(const std::filesystem::path& dir, std::uint64_t seed, int jobs,
                                     std::ostream* progress, const std::atomic<bool>* stop) {
  CollectionProtocol protocol = defaultCollectionProtocol(CollectionStrategy::kPrimitives, true);
  protocol.seed = seed;
  const std::filesystem::path samples = dir / "samples-primitives.csv";
  (void)collectOrReuse(protocol, samples, jobs, progress, stop);
  const SurfaceVariant variant = paperSurfaceVariants()[3];
  const LearnedSurface learned =
      learnSurface(variant, loadSampleSet(samples, variant.inputs), LearningParams{});
  if (!learned.surface) throw InputError("learning " + variant.name + ": " + learned.error);
  createDirectories(dir / "surfaces");
  learned.surface->save(dir / "surfaces" / (variant.name + ".json"));
  return {learned.surface, variant.name};
}

RockyScenarioResult prepareRockyScenario(const RockyScenarioParams& params,
                                         std::shared_ptr<const DecisionSurface> surface,
                                         const std::string& surface_name) {
  if (!surface) throw InputError("scenario rocky: no decision surface for the learned run");
  params.selector.validate();
  RockyScenarioResult result;
  result.params = params;
  result.surface_name = surface_name;
  result.terrain = generateRockyTerrain(terrainGeometry(defaultTerrainSize(TerrainKind::kRocky)),
                                        RockyTerrainParams{}, params.terrain_seed);
  WalkSetup base;
  base.terrain = result.terrain.heights;
  base.path = parseWalkPath(params.path);
  base.map_source = params.map_source;
  base.start = Eigen::Vector3d(result.terrain.start.x(), result.terrain.start.y(),
                               result.terrain.start_heading);
  base.seed = deriveSeed(params.seed, SeedStream::kScenarioRun, 0);
  base.record_scene = params.record_scene;
  base.stop = params.stop;
  result.nominal.setup = base;
  result.nominal.setup.planner.kind = PlannerSpec::Kind::kNominal;
  result.learned.setup = std::move(base);
  result.learned.setup.planner.kind = PlannerSpec::Kind::kLearned;
  result.learned.setup.planner.surface = std::move(surface);
  result.learned.setup.planner.selector = params.selector;
  return result;
}

RockyScenarioResult runRockyScenario(const RockyScenarioParams& params,
                                     std::shared_ptr<const DecisionSurface> surface,
                                     const std::string& surface_name, int jobs) {
  RockyScenarioResult result = prepareRockyScenario(params, std::move(surface), surface_name);
  RockyRun* runs[] = {&result.nominal, &result.learned};
  const std::size_t items[] = {0, 1};
  ParallelOptions parallel;
  parallel.jobs = jobs;
  forEachTrial(items, parallel, [&runs](std::size_t k) {
    runs[k]->result = runWalk(runs[k]->setup);
    runs[k]->highest_foothold = highestFoothold(runs[k]->result);
  });
  if (result.nominal.result.stopped || result.learned.result.stopped) {
    throw InputError("rocky scenario interrupted by a signal; nothing written");
  }
  return result;
}

void writeRockyScenario(const RockyScenarioResult& result, const std::filesystem::path& dir) {
  for (const auto* sub : {"nominal", "learned"})
    createDirectories(dir / sub);
  writeWalkResults(result.nominal.result, result.nominal.setup, dir / "nominal");
  writeWalkResults(result.learned.result, result.learned.setup, dir / "learned");
  saveHeightGrid(result.terrain.heights, dir / "terrain.csv");
  writeFileAtomically(dir / "path.csv", [&](std::ostream& out) {
    out << "x,y\n";
    for (const Eigen::Vector2d& p : result.terrain.path) {
      out << formatNumber(p.x()) << ',' << formatNumber(p.y()) << '\n';
    }
  });
  double tallest = 0.0;
  for (const Rock& rock : result.terrain.rocks)
    tallest = std::max(tallest, rock.height);
  nlohmann::json j;
  j["terrain"] = {{"kind", "rocky"},
                  {"seed", result.params.terrain_seed},
                  {"tallest_rock_m", tallest},
                  {"corridor_max_height_m", RockyTerrainParams{}.corridor_max_height},
                  {"start",
                   {{"x", result.terrain.start.x()},
                    {"y", result.terrain.start.y()},
                    {"heading_deg", result.terrain.start_heading * kDegreesPerRadian}}}};
  j["path"] = result.params.path;
  j["map_source"] = std::string(toString(result.params.map_source));
  j["seed"] = result.params.seed;
  j["surface"] = result.surface_name;
  j["nominal"] = runJson(result.nominal);
  j["learned"] = runJson(result.learned);
  writeFileAtomically(dir / "rocky.json", j.dump(2) + "\n");
}

std::vector<std::string> plotRockyScenario(const PlotTool& tool, const std::filesystem::path& dir,
                                           const std::filesystem::path& figures) {
  const std::string learned = "with selection=" + (dir / "learned").string();
  const std::string nominal = "without selection=" + (dir / "nominal").string();
  std::vector<std::string> problems;
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"fig8", "--run", learned, "--run", nominal, "--out", (figures / "fig8.png").string()},
           {"fig9", "--terrain", (dir / "terrain.csv").string(), "--waypoints",
            (dir / "path.csv").string(), "--run", nominal, "--run", learned, "--out",
            (figures / "fig9.png").string()},
           {"fig10", "--run", learned, "--run", nominal, "--out",
            (figures / "fig10.png").string()}}) {
    std::string problem = runPlot(tool, args);
    if (!problem.empty()) problems.push_back(std::move(problem));
  }
  return problems;
}

}  // namespace foothold
