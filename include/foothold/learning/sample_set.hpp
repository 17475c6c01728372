// Slip samples: what the robot measured where it put its feet.
//
// One sample is the terrain coefficients K1..K4 of the cell a foot landed on
// and the slip r = d/|f| measured over that stance (Belter et al. 2010, §V;
// docs/design.md "Slippage"). The file format is CSV with a header
// (csv_table.hpp):
//
//   K1,K2,K3,K4,slip[,descriptive columns...]
//
// in any column order. Descriptive columns (terrain kind, height, yaw, leg,
// seed, ...) are kept as text and ignored by the learner. A file is read for
// a given list of inputs: those columns and `slip` are required and must be
// finite numbers on every line; the other K columns may be absent (read as
// NaN) or hold "nan". K1, K2, K4 are metres, K3 radians, slip is unitless.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "foothold/core/csv_table.hpp"
#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/learning/coefficient_id.hpp"

namespace foothold {

/// One measured foothold.
struct Sample {
  TerrainCoefficients k;  ///< K1..K4 of the cell (NaN where not recorded)
  double slip = 0.0;      ///< r = d/|f| of the stance [-]
};

/// A set of samples with optional descriptive columns.
struct SampleSet {
  std::vector<Sample> samples;
  /// Names of the descriptive (non-K, non-slip) columns, in file order.
  std::vector<std::string> label_names;
  /// Descriptive fields, row-major: labels[s · label_names.size() + c].
  std::vector<std::string> labels;

  [[nodiscard]] std::size_t size() const noexcept { return samples.size(); }
};

/// Reads a sample table for `required_inputs`. InputError (with file:line for
/// a bad line) on: a missing required column or `slip`; a field of a K or
/// slip column that is not a number; a non-finite value in a required input
/// or in slip; no sample at all.
[[nodiscard]] SampleSet sampleSetFromTable(const CsvTable& table,
                                           const std::vector<CoefficientId>& required_inputs);

/// readCsvTable + sampleSetFromTable.
[[nodiscard]] SampleSet loadSampleSet(const std::filesystem::path& path,
                                      const std::vector<CoefficientId>& required_inputs);

/// Writes K1,K2,K3,K4,slip and the descriptive columns, atomically; numbers
/// round-trip exactly. InputError when labels does not match label_names.
void saveSampleSet(const SampleSet& samples, const std::filesystem::path& path);

}  // namespace foothold
