#include "foothold/selection/score_table.hpp"

#include <ostream>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"

namespace foothold {

void writeScoreTable(const std::filesystem::path& path, const GridGeometry& geometry,
                     const SelectionWorkspace& workspace, const FootholdChoice& choice) {
  const FeatureWindow& f = workspace.features;
  const std::size_t n = f.z.size();
  if (workspace.q.size() != n || workspace.exclusion.size() != n) {
    throw InputError("score table: the workspace was not filled by a planner");
  }
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "i,j,x,y,K1,K2,K3,K4,Q,excluded,z,chosen\n";
    for (int r = 0; r < f.size; ++r) {
      for (int c = 0; c < f.size; ++c) {
        const auto i = static_cast<std::size_t>(r * f.size + c);
        const CellIndex cell = f.mapCell(r, c);
        const Eigen::Vector2d xy = cellCentre(geometry, cell);
        out << cell.row << ',' << cell.col << ',' << formatNumber(xy.x()) << ','
            << formatNumber(xy.y()) << ',' << formatNumber(f.k1[i]) << ',' << formatNumber(f.k2[i])
            << ',' << formatNumber(f.k3[i]) << ',' << formatNumber(f.k4[i]) << ','
            << formatNumber(workspace.q[i]) << ',' << exclusionName(workspace.exclusion[i]) << ','
            << formatNumber(f.z[i]) << ','
            << (choice.found && choice.window_index == static_cast<int>(i) ? 1 : 0) << '\n';
      }
    }
  });
}

}  // namespace foothold
