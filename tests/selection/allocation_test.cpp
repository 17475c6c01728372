// The per-step paths allocate nothing: this program replaces the global
// operator new with one that counts, and checks the count stays unchanged
// across repeated searches and evaluations after a first (sizing) call.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "foothold/selection/baseline_planners.hpp"
#include "foothold/selection/surface_planner.hpp"
#include "selection/selection_fixtures.hpp"

// GCC 12 at -O2 inlines these replacements into the standard library's
// callers and then reports free() on "new" memory as mismatched; the pair
// below is consistent (malloc/free), so the warning is a false positive here.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
long g_allocations = 0;  // the tests run on one thread
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// The nothrow form too (std::stable_sort's temporary buffer uses it): every
// form of new this program can reach must pair with the delete below.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace foothold {
namespace {

TEST(Allocation, SearchesAndEvaluationsAllocateNothingAfterTheFirstCall) {
  const HeightGrid map = testing::stepMap(30, 0.015);
  CertaintyGrid certainty(map.geometry(), 5);
  Grid<std::uint8_t> inferred(map.geometry(), 0);
  const ReachabilityPredicate reachable = [](const Eigen::Vector3d& foot) {
    return foot.x() < 0.17;
  };
  const auto surface = testing::k2PenaltySurface();
  SurfacePlanner learned(surface);
  HeuristicPlanner heuristic;
  RandomPlanner random({}, 5);
  NominalPlanner nominal;
  FootholdPlanner* planners[] = {&learned, &heuristic, &random, &nominal};

  for (FootholdPlanner* planner : planners) {
    SelectionWorkspace workspace;
    const FootholdQuery first{.map = map, .nominal_xy = {0.15, 0.15}};
    (void)planner->choose(first, workspace);  // sizes the workspace
    const long before = g_allocations;
    for (int step = 0; step < 10; ++step) {
      const FootholdQuery query{.map = map,
                                .nominal_xy = {0.14 + 0.002 * step, 0.15},
                                .foot_direction = {0.1, 0.0, -1.0},
                                .certainty = &certainty,
                                .inferred = &inferred,
                                .reachable = &reachable};
      (void)planner->choose(query, workspace);
    }
    EXPECT_EQ(g_allocations, before) << planner->name();
  }

  std::vector<double> k1(100, 0.01), k2(100, 0.02), out(100);
  const long before = g_allocations;
  double sum = 0.0;
  for (int i = 0; i < 100; ++i) {
    sum += surface->evaluate(TerrainCoefficients{0.001 * i, 0.02, 3.0, 0.0});
    sum += surface->inBounds(TerrainCoefficients{0.001 * i, 0.02, 3.0, 0.0}) ? 1.0 : 0.0;
  }
  surface->evaluateColumns({k1.data(), k2.data(), nullptr, nullptr}, out.size(), out.data());
  EXPECT_EQ(g_allocations, before);
  EXPECT_TRUE(std::isfinite(sum + out[0]));
}

TEST(Allocation, TheCounterSeesAllocations) {
  const long before = g_allocations;
  // Through a volatile pointer, so that the compiler cannot elide the pair.
  std::vector<double>* volatile p = new std::vector<double>(1000);
  delete p;
  EXPECT_GE(g_allocations, before + 2);
}

}  // namespace
}  // namespace foothold
