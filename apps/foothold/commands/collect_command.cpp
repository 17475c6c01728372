// `foothold collect`: run a data-collection protocol (random footholds on
// rough terrain, or the ground-primitive sweep) in parallel simulated walks
// and write the slip samples (docs/experiments.md). The protocol, the
// journal, resume and shards are foothold::collectSamples (experiments).
#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/harness/progress_line.hpp"
#include "foothold/harness/sample_collection.hpp"
#include "foothold/harness/sample_journal.hpp"
#include "foothold/terrain/terrain_family.hpp"

namespace foothold::cli {
namespace {

struct CollectOptions {
  std::string strategy;
  std::size_t trials = 0;
  int jobs = 0;
  std::uint64_t seed = 1;
  std::string shard = "1/1";
  bool resume = false;
  bool quick = false;
  std::size_t stop_after = 0;
  double distance = std::numeric_limits<double>::quiet_NaN();  // unset: the strategy's
  std::string heights;
  std::string yaws_deg;
  std::string families;
  std::string out;
};

std::vector<double> parseList(const std::string& text, const std::string& option) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto v = parseNumber(item);
    if (!v) throw InputError(option + ": '" + item + "' is not a number");
    values.push_back(*v);
  }
  if (values.empty()) throw InputError(option + ": empty list");
  return values;
}

void runCollect(const CollectOptions& o) {
  CollectionProtocol protocol =
      defaultCollectionProtocol(parseCollectionStrategy(o.strategy), o.quick);
  protocol.seed = o.seed;
  if (o.trials > 0) protocol.trials = o.trials;
  if (!std::isnan(o.distance) && protocol.strategy == CollectionStrategy::kFamilies) {
    throw InputError("--distance: the families strategy walks each scene's own path");
  }
  if (!std::isnan(o.distance)) {  // the protocol's validation checks the range
    protocol.random.distance = o.distance;
    protocol.primitives.distance = o.distance;
  }
  if (!o.heights.empty()) protocol.primitives.heights = parseList(o.heights, "--heights");
  if (!o.yaws_deg.empty()) protocol.primitives.yaws_deg = parseList(o.yaws_deg, "--yaws-deg");
  if (!o.families.empty()) {
    protocol.families.families.clear();
    std::stringstream in(o.families);
    std::string item;
    while (std::getline(in, item, ','))
      protocol.families.families.push_back(parseTerrainFamily(item));
    // The default trial count follows the families chosen.
    if (o.trials == 0 && protocol.strategy == CollectionStrategy::kFamilies) {
      protocol.trials = 0;
      if (o.quick) protocol.trials = 2 * protocol.families.families.size();
    }
  }

  CollectionOptions options;
  options.out = o.out;
  options.jobs = o.jobs;
  options.shard = parseShard(o.shard);
  options.resume = o.resume;
  options.stop_after = o.stop_after;
  const bool terminal = ::isatty(::fileno(stderr)) != 0;
  ProgressLine line(terminal ? &std::cerr : nullptr,
                    fmt::format("collect {} {}", o.strategy, options.shard.text()));
  options.progress = [&line](const CollectionProgress& p) {
    line.update(p.done, p.total, p.resumed, fmt::format("{} samples", p.samples));
  };

  const InterruptFlag interrupt;
  options.stop = interrupt.flag();
  const CollectionSummary s = collectSamples(protocol, options);
  line.finish();

  const std::string failed =
      s.failed_trials.empty() ? "" : fmt::format(", {} failed", s.failed_trials.size());
  if (!s.complete) {
    std::cout << fmt::format(
        "collect {}: stopped after {} of {} trials ({} resumed{}), {} samples so far; continue "
        "with the same options and --resume (journal {})\n",
        o.strategy, s.resumed + s.ran, s.trials, s.resumed, failed, s.samples,
        sampleJournalPath(o.out).string());
    if (interrupt.raised()) {
      // Exit as interrupted, the shell's convention.
      std::cout << std::flush;
      std::signal(SIGINT, SIG_DFL);
      std::raise(SIGINT);
    }
    return;
  }
  std::cout << fmt::format(
      "collect {}: {} samples from {} trials ({} resumed{}, {} stances dropped) in {:.1f} s "
      "({:.2f} trials/s) -> {} (+ {})\n",
      o.strategy, s.samples, s.trials, s.resumed, failed, s.dropped, s.wall_time,
      s.wall_time > 0.0 ? static_cast<double>(s.ran) / s.wall_time : 0.0, o.out,
      sampleSidecarPath(o.out).filename().string());
}

}  // namespace

void addCollectCommand(CLI::App& app) {
  auto options = std::make_shared<CollectOptions>();
  CLI::App* sub = app.add_subcommand(
      "collect",
      "Collect slip samples in simulation: random footholds on random rough terrains "
      "(--strategy random), the seven ground primitives at every height and yaw under each "
      "tripod's feet (--strategy primitives), or random footholds on fresh scenes of every "
      "terrain family with failures labelled (--strategy families). Trials run in parallel; the "
      "samples are the same for any --jobs. Writes OUT (K1,K2,K3,K4,slip, descriptive columns "
      "and the terrain descriptors) and OUT.json (the protocol); OUT.journal while running "
      "(--resume continues it). See docs/experiments.md.");
  sub->add_option("--strategy", options->strategy, "random, primitives or families.")
      ->required()
      ->check(CLI::IsMember({"random", "primitives", "families"}));
  sub->add_option("--trials", options->trials,
                  "Number of trials (default: random 100 walks; primitives one sweep, 560, more "
                  "repeats the sweep with new random offsets; families 10 per family).")
      ->check(atLeast(1));
  sub->add_option("--jobs", options->jobs, "Worker threads (default 0: one per core).")
      ->check(atLeast(0));
  sub->add_option("--seed", options->seed, "Base seed of the protocol (default 1).");
  sub->add_option("--shard", options->shard,
                  "Run only part k of n (k/n, 1-based; trials t with t mod n = k-1), for job "
                  "arrays; join the parts with `foothold merge` (default 1/1).");
  sub->add_flag("--resume", options->resume, "Continue an interrupted run from OUT.journal.");
  sub->add_flag("--quick", options->quick,
                "The small protocol of `reproduce --quick` (random: 24 walks of 0.4 m; "
                "primitives: heights 0,2,4 cm, yaws 0,90,180,270 deg; families: 2 per family).");
  sub->add_option("--families", options->families,
                  "Families strategy: the terrain families, comma-separated (default all).");
  sub->add_option("--distance", options->distance,
                  "Walk length per trial [m] (default: random 0.5, primitives 0.08).");
  sub->add_option("--heights", options->heights,
                  "Primitive heights [m], comma-separated (default 0,0.01,0.02,0.03,0.04).");
  sub->add_option("--yaws-deg", options->yaws_deg,
                  "Primitive yaws [deg], comma-separated (default 0,45,...,315).");
  sub->add_option("--stop-after", options->stop_after,
                  "Start no new trial after this many completed (an interruption on purpose; "
                  "for tests).");
  sub->add_option("--out", options->out, "Output sample CSV.")->required();
  sub->callback([options] { runCollect(*options); });
}

}  // namespace foothold::cli
