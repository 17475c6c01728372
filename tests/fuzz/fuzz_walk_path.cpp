// The walk path strings of `foothold walk --path`, parsed and planned into
// body steps with the default gait.
#include "foothold/control/gait_params.hpp"
#include "foothold/control/walk_path.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foothold;
  const std::string_view text = fuzz::asText(data, size);
  fuzz::expectReturnOrInputError([&] {
    const std::vector<PathSegment> path = parseWalkPath(text);
    (void)planBodySteps(path, GaitParams{});
  });
  return 0;
}
