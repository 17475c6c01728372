// The learned selector against a straightforward evaluation of its
// definition (surface_planner.hpp): the optimised, vectorised path must
// give bit-identical scores, labels and choices on random windows.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "foothold/selection/surface_planner.hpp"
#include "selection/selection_fixtures.hpp"

namespace foothold {
namespace {

using testing::kResolution;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Smooth bumps, noise, a flat patch (many equal Q) and a few unknown cells.
HeightGrid randomMap(std::mt19937_64& rng) {
  HeightGrid map(testing::testGeometry(), 0.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.002);
  const double amplitude = 0.005 + 0.03 * unit(rng);
  const double wx = 10.0 + 30.0 * unit(rng);
  const double wy = 10.0 + 30.0 * unit(rng);
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c) {
      const double x = c * kResolution;
      const double y = r * kResolution;
      map(r, c) = amplitude * std::sin(wx * x) * std::cos(wy * y) + noise(rng);
      if (r >= 20 && r < 40 && c >= 25 && c < 45) map(r, c) = 0.01;  // flat patch
      if (unit(rng) < 0.03) map(r, c) = kNaN;
    }
  }
  return map;
}

struct Reference {
  std::vector<double> q;
  std::vector<ExclusionReason> reason;
  int best = -1;
  int acceptable = 0;
};

// The definition, cell by cell with the public single-point API.
Reference referenceSelection(const SurfacePlanner& selector, const FootholdQuery& query,
                             const SelectionWorkspace& ws) {
  const LearnedPlannerParams& params = selector.params();
  const DecisionSurface& surface = selector.surface();
  const FeatureWindow& f = ws.features;
  const std::size_t n = f.z.size();
  Reference ref;
  ref.q.assign(n, kNaN);
  ref.reason.assign(n, ExclusionReason::kNone);
  const GridGeometry& g = query.map.geometry();
  for (std::size_t i = 0; i < n; ++i) {
    const TerrainCoefficients k{f.k1[i], f.k2[i], f.k3[i], f.k4[i]};
    const double q = surface.evaluate(k) + params.k * k.k4;
    const CellIndex cell = f.mapCell(static_cast<int>(i) / f.size, static_cast<int>(i) % f.size);
    if (std::isnan(q) || std::isnan(f.z[i])) {
      ref.reason[i] = ExclusionReason::kUnknown;
      continue;
    }
    ref.q[i] = q;
    if (query.certainty != nullptr && !((*query.certainty)(cell) >= 2.0)) {
      ref.reason[i] = ExclusionReason::kLowCertainty;
    } else if (!surface.inBounds(k)) {
      ref.reason[i] = ExclusionReason::kOutsideTrainingBounds;
    } else if (q > params.q_max) {
      ref.reason[i] = ExclusionReason::kQAboveMax;
    } else if (query.reachable != nullptr &&
               !(*query.reachable)(
                   Eigen::Vector3d(cellCentre(g, cell).x(), cellCentre(g, cell).y(), f.z[i]))) {
      ref.reason[i] = ExclusionReason::kUnreachable;
    }
    if (ref.reason[i] != ExclusionReason::kNone) continue;
    ++ref.acceptable;
    const auto b = static_cast<std::size_t>(ref.best);
    if (ref.best < 0 || q < ref.q[b] || (q == ref.q[b] && f.k4[i] < f.k4[b])) {
      ref.best = static_cast<int>(i);
    }
  }
  return ref;
}

std::shared_ptr<const DecisionSurface> cubicSurface() {
  testing::CoefficientBox box;
  box.lower = {-0.03, 0.0, 2.2, 0.0};
  box.upper = {0.03, 0.03, 3.1, 0.05};
  const SampleSet samples =
      testing::makeSyntheticSamples(400, 0.01, testing::knownSlipPolynomial(3), 7, box);
  return std::make_shared<const DecisionSurface>(DecisionSurface::fit(
      trainingPointsFromSamples(samples, parseInputList("K1,K2,K3")), FitOptions{3}));
}

TEST(SurfacePlannerReference, OptimisedPathIsBitIdenticalToTheDefinitionOnRandomWindows) {
  const std::vector<std::shared_ptr<const DecisionSurface>> surfaces = {
      cubicSurface(), testing::k2PenaltySurface()};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::array<int, 8> reasons_seen{};
  int found = 0;
  int ties = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const HeightGrid map = randomMap(rng);
    CertaintyGrid certainty(map.geometry(), 5);
    for (std::uint8_t& c : certainty.values())
      c = unit(rng) < 0.1 ? 1 : 5;
    const double ks[] = {0.0, 3.5, 8.0};
    LearnedPlannerParams params;
    params.k = ks[trial % 3];
    params.q_max = trial % 4 == 0 ? 0.3 : std::numeric_limits<double>::infinity();
    SurfacePlanner selector(surfaces[static_cast<std::size_t>(trial % 2)], params);
    // Nominal footholds inside and near the edges (windows partly off the map).
    const Eigen::Vector2d nominal(-0.02 + 0.34 * unit(rng), -0.02 + 0.34 * unit(rng));
    const ReachabilityPredicate reach = [&](const Eigen::Vector3d& foot) {
      return foot.x() + foot.y() < nominal.x() + nominal.y() + 0.02;
    };
    FootholdQuery query{.map = map, .nominal_xy = nominal, .foot_direction = {0.1, 0.0, -1.0}};
    if (trial % 5 == 1) query.certainty = &certainty;
    if (trial % 3 == 2) query.reachable = &reach;
    SelectionWorkspace ws;
    const FootholdChoice choice = selector.choose(query, ws);
    const Reference ref = referenceSelection(selector, query, ws);
    for (std::size_t i = 0; i < ws.q.size(); ++i) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(ws.q[i]), std::bit_cast<std::uint64_t>(ref.q[i]))
          << "trial " << trial << " cell " << i;
      ASSERT_EQ(ws.exclusion[i], ref.reason[i]) << "trial " << trial << " cell " << i;
      ++reasons_seen[static_cast<std::size_t>(ref.reason[i])];
    }
    ASSERT_EQ(choice.found, ref.best >= 0) << trial;
    EXPECT_EQ(choice.window_index, ref.best) << trial;
    EXPECT_EQ(choice.acceptable_cells, ref.acceptable) << trial;
    if (ref.best >= 0) {
      ++found;
      EXPECT_EQ(std::bit_cast<std::uint64_t>(choice.q),
                std::bit_cast<std::uint64_t>(ref.q[static_cast<std::size_t>(ref.best)]));
      int equal = 0;
      for (std::size_t i = 0; i < ws.q.size(); ++i)
        equal += ws.q[i] == choice.q && ws.exclusion[i] == ExclusionReason::kNone ? 1 : 0;
      ties += equal > 1 ? 1 : 0;
    }
  }
  // The trials exercise every test and the tie-break.
  for (const ExclusionReason r :
       {ExclusionReason::kNone, ExclusionReason::kUnknown, ExclusionReason::kLowCertainty,
        ExclusionReason::kOutsideTrainingBounds, ExclusionReason::kQAboveMax,
        ExclusionReason::kUnreachable}) {
    EXPECT_GT(reasons_seen[static_cast<std::size_t>(r)], 0) << exclusionName(r);
  }
  EXPECT_GT(found, 60);
  EXPECT_GT(ties, 0) << "some windows have several acceptable cells of least Q";
}

}  // namespace
}  // namespace foothold
