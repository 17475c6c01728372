#include "foothold/features/feature_table.hpp"

#include <charconv>
#include <cmath>
#include <ostream>
#include <string>
#include <string_view>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

void appendInteger(std::string& line, int value) {
  char buffer[16];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  line.append(buffer, result.ptr);
}

}  // namespace

FeatureTableStats writeFeatureTable(const std::filesystem::path& path, const HeightGrid& map,
                                    const CoefficientMaps& k, const DescriptorBlock* descriptors) {
  const GridGeometry& g = map.geometry();
  for (const HeightGrid* grid : {&k.k1, &k.k2, &k.k3, &k.k4}) {
    if (!grid->geometry().sameAs(g)) {
      throw InputError("features table: the coefficient maps do not lie on the map's cells");
    }
  }
  if (descriptors != nullptr && (descriptors->rows != g.rows || descriptors->cols != g.cols ||
                                 descriptors->first.row != 0 || descriptors->first.col != 0)) {
    throw InputError("features table: the descriptors do not cover the map's cells");
  }
  FeatureTableStats stats;
  writeFileAtomically(path, [&](std::ostream& os) {
    std::string text = "i,j,x,y,z,K1,K2,K3,K4";
    if (descriptors != nullptr) {
      for (std::string_view name : descriptorNames()) {
        text += ',';
        text += name;
      }
    }
    text += '\n';
    constexpr std::size_t kFlushBytes = 1 << 20;
    for (int i = 0; i < g.rows; ++i) {
      for (int j = 0; j < g.cols; ++j) {
        const Eigen::Vector2d centre = cellCentre(g, {i, j});
        const std::array<double, 4> values = {k.k1(i, j), k.k2(i, j), k.k3(i, j), k.k4(i, j)};
        appendInteger(text, i);
        text += ',';
        appendInteger(text, j);
        for (double v : {centre.x(), centre.y(), map(i, j)}) {
          text += ',';
          appendNumber(text, v);
        }
        bool defined = true;
        for (std::size_t n = 0; n < values.size(); ++n) {
          text += ',';
          appendNumber(text, values[n]);
          stats.coefficients[n].add(values[n]);
          defined = defined && !std::isnan(values[n]);
        }
        if (descriptors != nullptr) {
          for (std::size_t d = 0; d < kDescriptorCount; ++d) {
            text += ',';
            appendNumber(text, descriptors->at(static_cast<Descriptor>(d), i, j));
          }
        }
        text += '\n';
        if (defined) ++stats.all_defined;
        if (text.size() > kFlushBytes) {
          os << text;
          text.clear();
        }
      }
    }
    os << text;
  });
  return stats;
}

}  // namespace foothold
