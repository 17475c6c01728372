// A CSV height map, alone and with a YAML sidecar: the input's first line
// that is exactly "---" splits it into the sidecar (before) and the map.
#include "foothold/grid/map_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foothold;
  const std::string_view text = fuzz::asText(data, size);
  const auto map = fuzz::scratchFile("map.csv");
  const auto sidecar = sidecarPath(map);
  const std::size_t split = text.find("\n---\n");
  if (split == std::string_view::npos) {
    fuzz::removeFile(sidecar);
    fuzz::writeFile(map, text);
  } else {
    fuzz::writeFile(sidecar, text.substr(0, split));
    fuzz::writeFile(map, text.substr(split + 5));
  }
  fuzz::expectReturnOrInputError([&] { (void)loadHeightGrid(map); });
  return 0;
}
