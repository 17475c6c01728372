// The text values of options that are not files: planner specs
// (`--planner`) and "x,y" and "x,y,z" vectors (`--start`, `--foot-dir`,
// `--size-m`, …); `--shard K/N` is in fuzz_collection_files. The first byte
// picks the reader; every input must parse or be an InputError.
#include "foothold/core/number_list.hpp"
#include "foothold/selection/planner_spec.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foothold;
  if (size == 0) return 0;
  const std::string_view text = fuzz::asText(data + 1, size - 1);
  fuzz::expectReturnOrInputError([&] {
    switch (data[0] % 3) {
      case 0:
        // No default model file: "learned" must be refused, not crash; a
        // .json name is read as a model file (mostly missing: an InputError).
        (void)plannerSpecFromText(text, fuzz::scratchFile("no-model.json"));
        break;
      case 1:
        (void)parseVector2(text, "--start");
        break;
      default:
        (void)parseVector3(text, "--foot-dir");
        break;
    }
  });
  return 0;
}
