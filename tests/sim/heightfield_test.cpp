// The height field's orientation: ODE's ray collider must see, at the world
// (x, y) of every grid cell (i, j), the height grid(i, j) — the check that the
// rotation and the reversed row order of ode_terrain are right.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "foothold/core/error.hpp"
#include "foothold/grid/grid.hpp"
#include "foothold/sim/hexapod_simulation.hpp"

namespace foothold {
namespace {

constexpr double kTolerance = 1e-9;
constexpr double kVertexTolerance = 1e-7;
const Eigen::Vector2d kOffVertex(1e-8, 0.7e-8);

// A terrain with no symmetry: every cell's height is different and the
// function distinguishes x from y and + from −.
HeightGrid asymmetricTerrain() {
  GridGeometry g;
  g.rows = 61;
  g.cols = 83;
  g.resolution = 0.01;
  g.origin = Eigen::Vector2d(-0.3, 0.45);
  HeightGrid grid(g);
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j) {
      grid(i, j) = 0.001 * i + 0.0003 * j * j / g.cols + 0.02 * std::sin(0.7 * i + 0.3 * j);
    }
  }
  return grid;
}

// A ray through a sample point exactly hits a vertex shared by six triangles,
// where ODE's ray-triangle test may report nothing; the rays are therefore
// moved 10 nm off the vertex (an error of < 1e-7 m at these slopes). ODE does
// not report hits on the field's outer boundary, so border cells are left out.
TEST(HeightfieldTest, RayAtEveryCellCentreHitsThatCellsHeight) {
  const HeightGrid grid = asymmetricTerrain();
  const HexapodSimulation sim(HexapodModel(), grid, SimulationParams{}, 1);
  for (int i = 1; i + 1 < grid.rows(); ++i) {
    for (int j = 1; j + 1 < grid.cols(); ++j) {
      const Eigen::Vector2d xy = cellCentre(grid.geometry(), {i, j}) + kOffVertex;
      const auto hit = sim.castRayDown(xy, 1.0);
      ASSERT_TRUE(hit.has_value()) << i << "," << j;
      ASSERT_NEAR(*hit, grid(i, j), kVertexTolerance) << "cell " << i << "," << j;
    }
  }
}

TEST(HeightfieldTest, SurfaceHeightMatchesOdeTriangulationBetweenCentres) {
  const HeightGrid grid = asymmetricTerrain();
  const HexapodSimulation sim(HexapodModel(), grid, SimulationParams{}, 1);
  std::mt19937_64 rng(7);
  const GridGeometry& g = grid.geometry();
  std::uniform_real_distribution<double> ux(g.origin.x(),
                                            g.origin.x() + (g.cols - 1) * g.resolution);
  std::uniform_real_distribution<double> uy(g.origin.y(),
                                            g.origin.y() + (g.rows - 1) * g.resolution);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector2d xy(ux(rng), uy(rng));
    const auto hit = sim.castRayDown(xy, 1.0);
    ASSERT_TRUE(hit.has_value());
    ASSERT_NEAR(*hit, sim.surfaceHeight(xy), kTolerance) << xy.transpose();
  }
}

TEST(HeightfieldTest, RayOutsideTheFieldMisses) {
  const HeightGrid grid = asymmetricTerrain();
  const HexapodSimulation sim(HexapodModel(), grid, SimulationParams{}, 1);
  EXPECT_FALSE(sim.castRayDown({-0.5, 0.8}, 1.0).has_value());
  EXPECT_TRUE(std::isnan(sim.surfaceHeight({-0.5, 0.8})));
}

TEST(HeightfieldTest, UnknownCellIsRejected) {
  HeightGrid grid = asymmetricTerrain();
  grid(3, 4) = std::nan("");
  EXPECT_THROW(HexapodSimulation(HexapodModel(), grid, SimulationParams{}, 1), InputError);
}

}  // namespace
}  // namespace foothold
