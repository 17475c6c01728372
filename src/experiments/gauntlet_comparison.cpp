#include "foothold/experiments/gauntlet_comparison.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/fnv1a.hpp"

namespace foothold {
namespace {

// The paired mean slips of one family: planner and reference, scene by scene.
struct Pairs {
  std::vector<double> planner, reference;
};

Pairs pairsOf(const GauntletResult& r, TerrainFamily family, const std::string& planner,
              std::string_view reference) {
  std::vector<double> mine(static_cast<std::size_t>(r.walks), std::nan(""));
  std::vector<double> theirs(mine);
  for (const GauntletWalk& w : r.runs) {
    if (w.family != family || w.index < 0 || w.index >= r.walks) continue;
    if (w.start_failed || w.diverged) continue;
    if (w.planner == planner) mine[static_cast<std::size_t>(w.index)] = w.mean_slip;
    if (w.planner == reference) theirs[static_cast<std::size_t>(w.index)] = w.mean_slip;
  }
  Pairs p;
  for (std::size_t i = 0; i < mine.size(); ++i) {
    if (std::isfinite(mine[i]) && std::isfinite(theirs[i])) {
      p.planner.push_back(mine[i]);
      p.reference.push_back(theirs[i]);
    }
  }
  return p;
}

// Mean slip ratio of the pairs `draw` picks (NaN when the reference's is 0).
double ratioOf(const Pairs& p, const std::vector<std::size_t>& draw) {
  double mine = 0.0, theirs = 0.0;
  for (std::size_t i : draw) {
    mine += p.planner[i];
    theirs += p.reference[i];
  }
  return theirs > 0.0 ? mine / theirs : std::nan("");
}

// The 2.5 % and 97.5 % points of the finite values (sorted in place).
std::pair<double, double> percentileInterval(std::vector<double>& values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  if (values.empty()) return {std::nan(""), std::nan("")};
  std::sort(values.begin(), values.end());
  const auto n = static_cast<double>(values.size());
  const auto low = static_cast<std::size_t>(std::floor(0.025 * (n - 1.0)));
  const auto high = static_cast<std::size_t>(std::ceil(0.975 * (n - 1.0)));
  return {values[low], values[high]};
}

}  // namespace

GauntletComparisons compareGauntletPlanners(const GauntletResult& result,
                                            std::string_view reference,
                                            const GauntletBootstrapOptions& options) {
  if (options.resamples < 100 || options.resamples > 1000000) {
    throw InputError("gauntlet comparison: resamples must be in [100, 1000000], got " +
                     std::to_string(options.resamples));
  }
  GauntletComparisons out;
  if (std::find(result.planners.begin(), result.planners.end(), reference) ==
      result.planners.end()) {
    return out;
  }
  out.reference = std::string(reference);
  for (const std::string& planner : result.planners) {
    if (planner == reference) continue;
    std::vector<Pairs> pairs;
    std::vector<std::size_t> family_rows;  // index into out.families of each entry of pairs
    for (TerrainFamily f : result.families) {
      Pairs p = pairsOf(result, f, planner, reference);
      GauntletComparison c;
      c.family = f;
      c.planner = planner;
      c.pairs = static_cast<int>(p.planner.size());
      for (std::size_t i = 0; i < p.planner.size(); ++i) {
        if (p.planner[i] < p.reference[i]) ++c.lower;
      }
      if (c.pairs > 0) {
        std::vector<std::size_t> all(p.planner.size());
        for (std::size_t i = 0; i < all.size(); ++i)
          all[i] = i;
        c.ratio = ratioOf(p, all);
        family_rows.push_back(out.families.size());
        pairs.push_back(std::move(p));
      }
      out.families.push_back(c);
    }
    // One stream per planner, so adding a planner changes no other's
    // intervals. Each resample draws every family's scenes anew: the
    // families' intervals and the mean's come from the same draws.
    Fnv1a64 name_hash;
    name_hash.add(planner);
    std::mt19937_64 rng(options.seed ^ name_hash.value());
    const auto resamples = static_cast<std::size_t>(options.resamples);
    std::vector<std::vector<double>> family_ratios(pairs.size());
    std::vector<double> mean_ratios(resamples);
    std::vector<std::size_t> draw;
    for (std::size_t s = 0; s < resamples; ++s) {
      double sum = 0.0;
      for (std::size_t k = 0; k < pairs.size(); ++k) {
        const std::size_t n = pairs[k].planner.size();
        draw.resize(n);
        for (std::size_t& i : draw)
          i = static_cast<std::size_t>(rng() % n);
        const double ratio = ratioOf(pairs[k], draw);
        family_ratios[k].push_back(ratio);
        sum += ratio;
      }
      mean_ratios[s] = sum / static_cast<double>(pairs.size());
    }
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      GauntletComparison& c = out.families[family_rows[k]];
      std::tie(c.ratio_low, c.ratio_high) = percentileInterval(family_ratios[k]);
    }
    GauntletMeanRatio mean;
    mean.planner = planner;
    mean.families = static_cast<int>(pairs.size());
    if (!pairs.empty()) {
      double sum = 0.0;
      for (std::size_t row : family_rows)
        sum += out.families[row].ratio;
      mean.mean_ratio = sum / static_cast<double>(pairs.size());
      std::tie(mean.low, mean.high) = percentileInterval(mean_ratios);
    }
    out.means.push_back(mean);
  }
  // Family-major, as the benchmark's table.
  std::stable_sort(out.families.begin(), out.families.end(),
                   [&](const GauntletComparison& a, const GauntletComparison& b) {
                     const auto rank = [&](TerrainFamily f) {
                       return std::find(result.families.begin(), result.families.end(), f) -
                              result.families.begin();
                     };
                     return rank(a.family) < rank(b.family);
                   });
  return out;
}

void writeGauntletComparisons(const GauntletComparisons& c, const std::filesystem::path& path) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "family,planner,reference,scenes,lower,ratio,ratio_low,ratio_high\n";
    for (const GauntletComparison& f : c.families) {
      out << toString(f.family) << ',' << f.planner << ',' << c.reference << ',' << f.pairs << ','
          << f.lower << ',' << formatNumber(f.ratio) << ',' << formatNumber(f.ratio_low) << ','
          << formatNumber(f.ratio_high) << '\n';
    }
    for (const GauntletMeanRatio& m : c.means) {
      out << "mean," << m.planner << ',' << c.reference << ',' << m.families << ",,"
          << formatNumber(m.mean_ratio) << ',' << formatNumber(m.low) << ',' << formatNumber(m.high)
          << '\n';
    }
  });
}

std::string gauntletComparisonMarkdown(const GauntletComparisons& c, int heading_level) {
  if (c.means.empty()) return {};
  const auto fixed = [](double v) {
    return std::isfinite(v) ? fmt::format("{:.2f}", v) : std::string("–");
  };
  std::ostringstream md;
  md << std::string(static_cast<std::size_t>(std::clamp(heading_level, 1, 6)), '#') << " Against "
     << c.reference << "\n\n"
     << "Each planner's mean slip over the scenes both it and " << c.reference
     << " walked, as a ratio to " << c.reference
     << "'s (below 1: it slipped less), the scenes on which it slipped less, and a 95 % "
        "bootstrap interval of the ratio over the scenes. An interval that contains 1 does not "
        "tell the two apart.\n\n"
     << "| family | planner | scenes | lower slip on | ratio | 95 % interval |\n"
     << "|---|---|---|---|---|---|\n";
  for (const GauntletComparison& f : c.families) {
    md << "| " << toString(f.family) << " | " << f.planner << " | " << f.pairs << " | " << f.lower
       << " | " << fixed(f.ratio) << " | " << fixed(f.ratio_low) << "–" << fixed(f.ratio_high)
       << " |\n";
  }
  for (const GauntletMeanRatio& m : c.means) {
    md << "| **mean over " << m.families << " families** | " << m.planner << " | | | **"
       << fixed(m.mean_ratio) << "** | " << fixed(m.low) << "–" << fixed(m.high) << " |\n";
  }
  return md.str();
}

}  // namespace foothold
