// A slip-sample table: parsed as CSV, then read as samples of K1, K2 (the
// paper's two-input surface) and of every K, as `foothold learn` reads it.
#include "foothold/core/csv_table.hpp"
#include "foothold/learning/sample_set.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foothold;
  const std::string text(fuzz::asText(data, size));
  fuzz::expectReturnOrInputError([&] {
    const CsvTable table = parseCsvTable(text, "samples.csv");
    fuzz::expectReturnOrInputError([&] {
      (void)sampleSetFromTable(table, {CoefficientId::kK1, CoefficientId::kK2});
    });
    (void)sampleSetFromTable(
        table, {CoefficientId::kK1, CoefficientId::kK2, CoefficientId::kK3, CoefficientId::kK4});
  });
  return 0;
}
