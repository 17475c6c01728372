// A 16-bit PNG height map with a YAML sidecar: the input's first 2 bytes give
// the sidecar's length (little-endian), then the sidecar, then the PNG.
#include "foothold/grid/map_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foothold;
  if (size < 2) return 0;
  const std::size_t yaml_size = std::min<std::size_t>(size - 2, data[0] | (data[1] << 8));
  const std::string_view text = fuzz::asText(data + 2, size - 2);
  const auto map = fuzz::scratchFile("map.png");
  fuzz::writeFile(sidecarPath(map), text.substr(0, yaml_size));
  fuzz::writeFile(map, text.substr(yaml_size));
  fuzz::expectReturnOrInputError([&] { (void)loadHeightGrid(map); });
  return 0;
}
