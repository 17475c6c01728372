// The terrain-family benchmark: aggregation by rule, independence of the job
// count, and `foothold gauntlet` end to end on a tiny plan.
#include "foothold/experiments/gauntlet.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "foothold/core/error.hpp"
#include "support/collection_test_support.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;
using testing_support::readFile;
using testing_support::runCli;
using testing_support::ScratchDirectory;

GauntletWalk walkOf(const char* planner, double slip, bool fell = false,
                    FallCauseKind cause = FallCauseKind::kNone) {
  GauntletWalk w;
  w.family = TerrainFamily::kPits;
  w.planner = planner;
  w.mean_slip = slip;
  w.fell = fell;
  w.completed = !fell;
  w.fall_cause.kind = cause;
  w.heading_error = 0.1;
  w.steps_not_achievable = 1;
  return w;
}

// Four walks on pits of which one fell, one failed to start and one
// diverged, and one of another planner.
std::vector<GauntletWalk> mixedPitsWalks() {
  std::vector<GauntletWalk> walks{walkOf("heuristic", 0.1), walkOf("heuristic", 0.3),
                                  walkOf("heuristic", 0.2, true, FallCauseKind::kFootInGap),
                                  walkOf("nominal", 0.9)};
  GauntletWalk start = walkOf("heuristic", std::nan(""));
  start.start_failed = true;
  walks.push_back(start);
  GauntletWalk diverged = walkOf("heuristic", std::nan(""));
  diverged.diverged = true;
  walks.push_back(diverged);
  return walks;
}

// Choosing by walking: a fall, a failed start and a divergence each cost the
// failure cost; other planners and families are not counted.
TEST(GauntletCellTest, WalkCostCountsEveryFailureAtTheFailureCost) {
  std::vector<GauntletWalk> walks = mixedPitsWalks();
  GauntletWalk other = walkOf("heuristic", 5.0);
  other.family = TerrainFamily::kRubble;
  walks.push_back(other);
  const GauntletWalkCost c = gauntletWalkCost(walks, TerrainFamily::kPits, "heuristic", 1.0);
  EXPECT_EQ(c.walks, 5);
  EXPECT_EQ(c.failures, 3);
  EXPECT_DOUBLE_EQ(c.mean_cost, (0.1 + 0.3 + 1.0 + 1.0 + 1.0) / 5.0);
  const GauntletWalkCost none = gauntletWalkCost(walks, TerrainFamily::kStairs, "heuristic", 1.0);
  EXPECT_EQ(none.walks, 0);
  EXPECT_TRUE(std::isnan(none.mean_cost));
}

TEST(GauntletCellTest, AggregatesByTheDocumentedRules) {
  const std::vector<GauntletWalk> walks = mixedPitsWalks();
  const GauntletCell c = summariseGauntletCell(TerrainFamily::kPits, "heuristic", walks);
  EXPECT_EQ(c.runs, 5);
  EXPECT_EQ(c.falls, 1);
  EXPECT_EQ(c.start_failures, 1);
  EXPECT_EQ(c.diverged, 1);
  EXPECT_EQ(c.falls_by_cause[0], 1);  // foot_in_gap first in kFallCauses
  EXPECT_NEAR(c.mean_slip, 0.2, 1e-12);
  EXPECT_NEAR(c.std_slip, 0.1, 1e-12);
  // Only the walks that did not fall have a heading error.
  EXPECT_NEAR(c.mean_abs_heading_error_deg, 0.1 * 180.0 / M_PI, 1e-9);
  EXPECT_EQ(c.steps_not_achievable, 3);
}

TEST(GauntletOptionsTest, RefusesAnEmptyOrRepeatedPlan) {
  GauntletOptions o;
  EXPECT_THROW(o.validate(), InputError);  // no planner
  o.planners.push_back({"nominal", parsePlannerSpec("nominal")});
  o.validate();
  o.walks = 0;
  EXPECT_THROW(o.validate(), InputError);
  o.walks = 1;
  o.families = {TerrainFamily::kPits, TerrainFamily::kPits};
  EXPECT_THROW(o.validate(), InputError);
  o.families = {TerrainFamily::kPits};
  o.planners.push_back({"nominal", parsePlannerSpec("nominal")});
  EXPECT_THROW(o.validate(), InputError);
  o.planners.pop_back();
  PlannerSpec learned;
  learned.kind = PlannerSpec::Kind::kLearned;
  o.planners.push_back({"learned", learned});
  EXPECT_THROW(o.validate(), InputError);  // no surface
}

// A plan of 4 short walks: 2 families × 2 planners × 1 walk.
GauntletOptions smallPlan() {
  GauntletOptions o;
  o.families = {TerrainFamily::kBlocks, TerrainFamily::kStairs};
  o.planners = {{"nominal", parsePlannerSpec("nominal")},
                {"heuristic", parsePlannerSpec("heuristic")}};
  o.walks = 1;
  o.seed = 3;
  o.jobs = 1;
  return o;
}

TEST(GauntletRunTest, ResultsDoNotDependOnTheJobCount) {
  GauntletOptions o = smallPlan();
  const GauntletResult one = runGauntlet(o);
  o.jobs = 2;
  const GauntletResult two = runGauntlet(o);
  ASSERT_EQ(one.runs.size(), 4u);
  ASSERT_EQ(two.runs.size(), 4u);
  for (std::size_t k = 0; k < one.runs.size(); ++k) {
    EXPECT_EQ(one.runs[k].planner, two.runs[k].planner);
    EXPECT_EQ(one.runs[k].scene_seed, two.runs[k].scene_seed);
    EXPECT_EQ(one.runs[k].fell, two.runs[k].fell);
    EXPECT_EQ(one.runs[k].start_failed, two.runs[k].start_failed);
    if (std::isfinite(one.runs[k].mean_slip)) {
      EXPECT_EQ(one.runs[k].mean_slip, two.runs[k].mean_slip);  // bit for bit
    }
  }
  // Every planner walks the same scenes.
  EXPECT_EQ(one.runs[0].scene_seed, one.runs[1].scene_seed);
  EXPECT_EQ(one.runs[0].walk_seed, one.runs[1].walk_seed);
}

// The small plan, journaled into `journal`.
GauntletOptions journaledPlan(const fs::path& journal) {
  GauntletOptions o = smallPlan();
  o.journal = journal;
  return o;
}

// Every field but the wall time, which a resumed walk keeps from its run.
void expectSameWalks(const GauntletResult& a, const GauntletResult& b) {
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t k = 0; k < a.runs.size(); ++k) {
    const GauntletWalk& x = a.runs[k];
    const GauntletWalk& y = b.runs[k];
    EXPECT_EQ(x.family, y.family);
    EXPECT_EQ(x.planner, y.planner);
    EXPECT_EQ(x.index, y.index);
    EXPECT_EQ(x.scene_seed, y.scene_seed);
    EXPECT_EQ(x.walk_seed, y.walk_seed);
    EXPECT_EQ(x.completed, y.completed);
    EXPECT_EQ(x.fell, y.fell);
    EXPECT_EQ(x.fall_cause.kind, y.fall_cause.kind);
    EXPECT_EQ(x.start_failed, y.start_failed);
    EXPECT_EQ(x.error, y.error);
    EXPECT_EQ(x.slip_samples, y.slip_samples);
    EXPECT_EQ(x.steps_not_achievable, y.steps_not_achievable);
    if (std::isfinite(x.mean_slip) || std::isfinite(y.mean_slip)) {
      EXPECT_EQ(x.mean_slip, y.mean_slip);  // bit for bit, through the journal
    }
    EXPECT_EQ(x.heading_error, y.heading_error);
    EXPECT_EQ(x.distance, y.distance);
    EXPECT_EQ(x.sim_time, y.sim_time);
  }
}

class GauntletJournalTest : public ScratchDirectory {};

TEST_F(GauntletJournalTest, AStoppedBenchmarkResumesToTheResultOfOneThatRanThrough) {
  GauntletOptions whole = journaledPlan(dir_ / "whole.journal");
  const GauntletResult reference = runGauntlet(whole);

  GauntletOptions o = journaledPlan(dir_ / "g.journal");
  bool stop = false;  // raised when the first walk has finished
  o.progress = [&stop](std::size_t, std::size_t) { stop = true; };
  o.stop_requested = [&stop] { return stop; };
  try {
    (void)runGauntlet(o);
    FAIL() << "a stopped benchmark returned a result";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("g.journal"), std::string::npos) << e.what();
  }
  ASSERT_TRUE(fs::exists(o.journal));
  // Without --resume the journal is refused, not overwritten.
  o.stop_requested = nullptr;
  EXPECT_THROW((void)runGauntlet(o), InputError);

  // The walk the journal holds is kept as it ran (its wall time says so), not run again.
  std::istringstream lines(readFile(o.journal));
  std::string identity, first;
  std::getline(lines, identity);
  std::getline(lines, first);
  const nlohmann::json journaled = nlohmann::json::parse(first);
  const auto item = journaled["item"].get<std::size_t>();
  const double journaled_wall_time = journaled["record"]["wall_time"].get<double>();

  o.resume = true;
  std::vector<std::size_t> reported;
  o.progress = [&reported](std::size_t done, std::size_t) { reported.push_back(done); };
  const GauntletResult resumed = runGauntlet(o);
  EXPECT_EQ(reported, (std::vector<std::size_t>{1, 2, 3, 4}));
  EXPECT_EQ(resumed.runs[item].wall_time, journaled_wall_time);
  expectSameWalks(reference, resumed);
  ASSERT_EQ(resumed.cells.size(), reference.cells.size());
  for (std::size_t c = 0; c < resumed.cells.size(); ++c) {
    EXPECT_EQ(resumed.cells[c].falls, reference.cells[c].falls);
  }
}

TEST_F(GauntletJournalTest, DropsATornLastLineAndRefusesAnotherPlan) {
  GauntletOptions o = journaledPlan(dir_ / "g.journal");
  std::size_t finished = 0;  // stop when two walks have finished
  o.progress = [&finished](std::size_t, std::size_t) { ++finished; };
  o.stop_requested = [&finished] { return finished >= 2; };
  EXPECT_THROW((void)runGauntlet(o), InputError);
  std::string text = readFile(o.journal);
  ASSERT_EQ(std::count(text.begin(), text.end(), '\n'), 3);  // identity and two walks
  // A kill in the middle of a write leaves a torn line.
  {
    std::ofstream out(o.journal, std::ios::binary | std::ios::app);
    out << "{\"item\": 3, \"record\": {\"family\"";
  }
  o.stop_requested = nullptr;
  o.resume = true;
  std::size_t ran = 0;
  o.progress = [&ran](std::size_t, std::size_t) { ++ran; };
  (void)runGauntlet(o);
  EXPECT_EQ(ran, 1u + 2u);

  // Another seed is another plan.
  GauntletOptions other = journaledPlan(dir_ / "other.journal");
  other.stop_requested = [] { return true; };
  EXPECT_THROW((void)runGauntlet(other), InputError);
  other.stop_requested = nullptr;
  other.seed = 4;
  other.resume = true;
  try {
    (void)runGauntlet(other);
    FAIL() << "a journal of another plan was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("belongs to another benchmark"), std::string::npos)
        << e.what();
  }
  // A corrupt line before the last is an error, not a silent skip.
  GauntletOptions edited = journaledPlan(dir_ / "g.journal");
  edited.resume = true;
  {
    std::ofstream out(edited.journal, std::ios::binary | std::ios::app);
    out << "not a walk\n"
        << "{}\n";
  }
  EXPECT_THROW((void)runGauntlet(edited), InputError);
}

class GauntletCommand : public ScratchDirectory {};

TEST_F(GauntletCommand, WritesEveryFileAndColumnOfATinyPlan) {
  const fs::path out = dir_ / "g";
  const auto r = runCli(
      "gauntlet --walks 1 --families pits,stairs --planners nominal,heuristic "
      "--jobs 2 --seed 2 --out " +
      out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("gauntlet: 4 walks"), std::string::npos) << r.output;

  std::istringstream csv(readFile(out / "gauntlet.csv"));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "family,planner,runs,falls,mean_slip,std_slip,mean_abs_heading_error_deg,"
            "steps_not_achievable,start_failures,falls_foot_in_gap,falls_leg_out_of_reach,"
            "falls_tip_over,falls_trunk_contact,diverged");
  std::vector<std::string> rows;
  while (std::getline(csv, line))
    rows.push_back(line);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].rfind("pits,nominal,1,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[1].rfind("pits,heuristic,1,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("stairs,nominal,1,", 0), 0u) << rows[2];
  EXPECT_EQ(rows[3].rfind("stairs,heuristic,1,", 0), 0u) << rows[3];
  for (const std::string& row : rows)
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), 13) << row;

  std::istringstream walks(readFile(out / "walks.csv"));
  std::getline(walks, header);
  EXPECT_EQ(header.rfind("family,planner,walk,scene_seed,walk_seed,outcome,fall_cause", 0), 0u);
  int walk_rows = 0;
  while (std::getline(walks, line))
    ++walk_rows;
  EXPECT_EQ(walk_rows, 4);

  const nlohmann::json j = nlohmann::json::parse(readFile(out / "gauntlet.json"));
  EXPECT_EQ(j["protocol"]["walks"], 1);
  EXPECT_EQ(j["cells"].size(), 4u);
  EXPECT_EQ(j["walks"].size(), 4u);

  const std::string report = readFile(out / "report.md");
  EXPECT_NE(report.find("| pits | heuristic | 1 |"), std::string::npos) << report;
  EXPECT_NE(report.find("### stairs"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "terrains" / "pits.csv"));
  // The figures, where matplotlib is there (scripts/install-deps installs it).
  if (r.output.find("no figures") == std::string::npos) {
    EXPECT_GT(fs::file_size(out / "gauntlet.png"), 1000u);
    EXPECT_GT(fs::file_size(out / "terrain-pits.png"), 1000u);
    EXPECT_NE(report.find("![mean slip and falls per family](gauntlet.png)"), std::string::npos);
  }
}

TEST_F(GauntletCommand, ALeftJournalIsContinuedOnlyWithResumeAndOnlyForItsPlan) {
  const fs::path out = dir_ / "g";
  fs::create_directories(out);
  std::ofstream(out / "gauntlet.journal") << "{\"gauntlet_journal\": 1, \"seed\": 99}\n";
  const std::string args =
      "gauntlet --walks 1 --families pits --planners nominal --jobs 1 --out " + out.string();
  auto r = runCli(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("continue it with --resume"), std::string::npos) << r.output;
  r = runCli(args + " --resume");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("belongs to another benchmark"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "gauntlet.csv"));

  fs::remove(out / "gauntlet.journal");
  r = runCli(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "gauntlet.csv"));
  EXPECT_FALSE(fs::exists(out / "gauntlet.journal"));  // done: nothing left to resume
}

// walks.csv without its wall-time column (a resumed walk keeps the time of
// its first run).
std::string walksWithoutWallTime(const fs::path& file) {
  std::istringstream in(readFile(file));
  std::string line, kept;
  while (std::getline(in, line))
    kept += line.substr(0, line.rfind(',')) + "\n";
  return kept;
}

TEST_F(GauntletCommand, ASignalStopsItAndResumeFinishesTheSameWalks) {
  const std::string plan =
      "gauntlet --walks 3 --families pits --planners nominal,heuristic --jobs 1";
  const fs::path whole = dir_ / "whole";
  ASSERT_EQ(runCli(plan + " --out " + whole.string()).exit_code, 0);

  const fs::path out = dir_ / "stopped";
  const test_support::CliResult stopped = test_support::runCliAndTerminate(
      plan + " --out " + out.string(), (out / "gauntlet.journal").string(), 1.0);
  EXPECT_EQ(stopped.exit_code, 2) << stopped.output;
  EXPECT_NE(stopped.output.find("--resume"), std::string::npos) << stopped.output;
  EXPECT_TRUE(fs::exists(out / "gauntlet.journal"));
  EXPECT_FALSE(fs::exists(out / "walks.csv"));

  const auto resumed = runCli(plan + " --resume --out " + out.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(walksWithoutWallTime(out / "walks.csv"), walksWithoutWallTime(whole / "walks.csv"));
  EXPECT_EQ(readFile(out / "gauntlet.csv"), readFile(whole / "gauntlet.csv"));
}

TEST_F(GauntletCommand, BadInputExitsTwo) {
  const std::string out = " --out " + (dir_ / "bad").string();
  for (const std::string args :
       {"gauntlet --walks 0 --planners nominal", "gauntlet --families nope --planners nominal",
        "gauntlet --planners nominal,sideways", "gauntlet --planners nominal,,random",
        "gauntlet --planners learned --surface /nonexistent.json",
        "gauntlet --planners nominal --map-source dreams"}) {
    const auto r = runCli(args + out);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("error"), std::string::npos) << args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "bad" / "gauntlet.csv")) << args;
  }
}

}  // namespace
}  // namespace foothold
