// The learned-scorer files: a decision surface and a slip model, each parsed
// from the same text, and a prediction from whatever parses.
#include <vector>

#include "foothold/learning/decision_surface.hpp"
#include "foothold/learning/slip_model.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foothold;
  const std::string_view text = fuzz::asText(data, size);
  fuzz::expectReturnOrInputError([&] {
    const DecisionSurface surface = DecisionSurface::fromJson(text, "surface.json");
    (void)surface.evaluate(TerrainCoefficients{0.01, 0.02, 0.3, 0.004});
  });
  fuzz::expectReturnOrInputError([&] {
    const SlipModel model = SlipModel::fromJson(text, "model.json");
    const std::vector<double> inputs(model.inputNames().size(), 0.01);
    (void)model.predict(inputs);
  });
  return 0;
}
