// The YAML configuration readers: the first byte picks the reader (robot,
// gait, sensor, elevation map, simulation engine), the rest is the file's
// text.
#include "foothold/control/gait_params.hpp"
#include "foothold/mapping/mapping_config.hpp"
#include "foothold/robot/hexapod_yaml.hpp"
#include "foothold/sim/simulation_yaml.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foothold;
  if (size < 1) return 0;
  const std::string_view text = fuzz::asText(data + 1, size - 1);
  fuzz::expectReturnOrInputError([&] {
    switch (data[0] % 5) {
      case 0:
        (void)parseHexapodModel(text, "robot.yaml");
        break;
      case 1:
        (void)parseGaitParams(text, "gait.yaml");
        break;
      case 2:
        (void)parseSensorParams(text, "sensor.yaml");
        break;
      case 3:
        (void)parseElevationMapParams(text, {}, "elevation_map.yaml");
        break;
      default:
        (void)parseSimulationParams(text, "simulation.yaml");
        break;
    }
  });
  return 0;
}
