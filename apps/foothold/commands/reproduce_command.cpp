// `foothold reproduce`: the paper's experiments end to end — collection,
// learning, Figs. 4–10 and a report that sets each finding beside
// foothold's measured number (docs/experiments.md). The work is
// foothold::reproducePaper (experiments).
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/core/error.hpp"
#include "foothold/experiments/reproduction.hpp"
#include "foothold/harness/progress_line.hpp"
#include "foothold/viewer/offscreen_render.hpp"
#include "foothold/viewer/run_directory.hpp"

namespace foothold::cli {
namespace {

struct ReproduceCommandOptions {
  bool quick = false;
  int jobs = 0;
  std::uint64_t seed = 1;
  bool no_sensor = false;
  bool resume = false;
  std::string plots;
  std::string out;
};

void runReproduce(const ReproduceCommandOptions& o) {
  ReproduceOptions options;
  options.out = o.out;
  options.plan = reproductionPlan(o.quick, o.seed);
  options.plan.sensor_evaluation = !o.no_sensor;
  options.jobs = o.jobs;
  options.resume = o.resume;
  if (!o.plots.empty()) options.plot_script = o.plots;
  options.log = &std::cout;
  if (::isatty(::fileno(stderr)) != 0) options.progress = &std::cerr;
  const InterruptFlag interrupt;
  options.stop = interrupt.flag();
  options.render_walk = [](const std::filesystem::path& run_dir, const std::filesystem::path& png) {
    renderOverview(loadRunDirectory(run_dir).recording, png);
  };
  const ReproduceResult r = [&] {
    try {
      return reproducePaper(options);
    } catch (const InputError& e) {
      const std::string message = e.what();
      if (!interrupt.raised() || message.find("--resume") != std::string::npos) throw;
      throw InputError(message + "; continue with the same options and --resume");
    }
  }();
  std::cout << "\nfindings:\n";
  for (std::size_t k = 0; k < r.findings.size(); ++k) {
    std::cout << fmt::format("  {:>2}. [{}] {}: {}\n", k + 1, toString(r.findings[k].verdict),
                             r.findings[k].figure, r.findings[k].id);
  }
  for (const std::string& p : r.problems)
    std::cout << "problem: " << p << '\n';
  std::cout << fmt::format("reproduce: done in {} -> {}\n", formatDuration(r.wall_time),
                           r.report.string());
}

}  // namespace

void addReproduceCommand(CLI::App& app) {
  auto options = std::make_shared<ReproduceCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "reproduce",
      "Reproduce the paper's results in one run: collect samples (random and primitives), learn "
      "the four surfaces (Figs. 4, 5), assess a window (Fig. 6), compare the planners (Fig. 7, "
      "also on the sensor map), walk the rocky scenario (Figs. 8-10), and write OUT/report.md "
      "and OUT/report.json with each finding, foothold's number and a verdict. After a stop, run "
      "it again with "
      "--resume and the same OUT: it keeps every finished stage and walk. See "
      "docs/experiments.md.");
  sub->add_flag("--quick", options->quick,
                "Smaller protocols (within 10 minutes on 2 cores; the full run within an hour).");
  sub->add_option("--jobs", options->jobs, "Worker threads (default 0: one per core).")
      ->check(atLeast(0));
  sub->add_option("--seed", options->seed, "Base seed of everything (default 1).");
  sub->add_flag("--no-sensor", options->no_sensor,
                "Skip the Fig. 7 evaluation on the sensor's map.");
  sub->add_flag("--resume", options->resume,
                "Continue a stopped run in OUT: finished collections, Fig. 7 walks, the rocky "
                "scenario and benchmark walks are kept from their journals.");
  sub->add_option("--plots", options->plots,
                  "The figure script (default: $FOOTHOLD_PLOTS, else scripts/plots of the source "
                  "tree).");
  sub->add_option("--out", options->out, "Output directory (created).")->required();
  sub->callback([options] { runReproduce(*options); });
}

}  // namespace foothold::cli
