// The recording of a walk that the 3-D viewer replays (docs/recording.md).
//
// runWalk collects it when WalkSetup::record_scene is on: the terrain grid
// (so a run directory is self-contained), the sizes of the robot's bodies
// once, the world pose of every body at a fixed frame rate with each foot's
// contact, every stance's first and last contact point (its slip), and every
// foothold search's window of scores Q with the exclusion labels, the
// nominal foothold and the chosen cell. writeWalkResults stores it as
// DIR/recording.bin.gz: a versioned little-endian binary stream, gzip'd.
// Reading checks the magic, the version and every size, and throws
// InputError naming the file on anything missing, truncated or corrupt.
//
// This is plain data with no graphics and no physics types: the walk runner
// writes it without depending on OpenGL, and the viewer reads it without
// depending on the simulator.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foothold/grid/grid.hpp"
#include "foothold/robot/body_geometry.hpp"
#include "foothold/robot/hexapod_model.hpp"

namespace foothold {

/// File name of the recording inside a run directory.
inline constexpr std::string_view kWalkRecordingFileName = "recording.bin.gz";
/// Format version written; readers refuse any other.
inline constexpr std::uint32_t kWalkRecordingVersion = 1;

/// The scene at one instant.
struct RecordedFrame {
  double time = 0.0;  ///< simulated [s]
  BodyPoses bodies;
  std::array<bool, kLegCount> contact{};
  /// Mean contact point of each foot [m]; NaN without contact.
  std::array<Eigen::Vector3d, kLegCount> contact_point{};
};

/// One completed stance of one foot.
struct RecordedStance {
  int leg = 0;
  double start_time = 0.0;  ///< touch-down [s]
  double end_time = 0.0;    ///< lift-off [s]
  /// First and last contact point of the stance [m] (NaN: never in contact);
  /// the slip is the arrow from the first to the last.
  Eigen::Vector3d first_contact =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d last_contact =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double slip = std::numeric_limits<double>::quiet_NaN();  ///< r = d / |f| (NaN: none)
};

/// One foothold search: the planner's W × W window around the nominal foothold.
struct RecordedSearch {
  double time = 0.0;  ///< simulated time of the search [s]
  int leg = 0;
  Eigen::Vector2d nominal = Eigen::Vector2d::Zero();  ///< nominal foothold [m]
  CellIndex first;                                    ///< map cell of window entry (0, 0)
  int size = 0;                                       ///< cells per side
  /// Row-major W × W scores (lower is better; NaN where the planner has none).
  std::vector<float> q;
  /// Row-major W × W ExclusionReason values (0 = acceptable).
  std::vector<std::uint8_t> exclusion;
  int chosen = -1;  ///< window index of the chosen cell; -1: nothing acceptable
};

/// Everything the viewer shows of one walk.
struct WalkRecording {
  double frame_rate = 50.0;  ///< frames per second [Hz]
  std::string planner;       ///< planner name
  std::string map_source;    ///< "truth" / "sensor"
  BodyShapes shapes;
  HeightGrid terrain;  ///< the true terrain [m]
  /// Certainty of the sensor's map at the end of the run (map source sensor only).
  std::optional<Grid<double>> certainty;
  std::vector<RecordedFrame> frames;  ///< in time order
  std::vector<RecordedStance> stances;
  std::vector<RecordedSearch> searches;  ///< in time order
};

/// The recording as the bytes of recording.bin.gz (gzip of the binary stream).
[[nodiscard]] std::string encodeWalkRecording(const WalkRecording& recording);
/// Parses those bytes; InputError naming `source` when they are not a valid
/// recording of this version (bad gzip, magic, version, sizes, truncation).
[[nodiscard]] WalkRecording decodeWalkRecording(std::string_view bytes, std::string_view source);

/// Writes `recording` to `path` atomically.
void saveWalkRecording(const WalkRecording& recording, const std::filesystem::path& path);
/// Reads a recording; InputError when the file is missing or invalid.
[[nodiscard]] WalkRecording loadWalkRecording(const std::filesystem::path& path);

/// Index of the last frame at or before `time` (0 when before the first);
/// the recording must have frames.
[[nodiscard]] std::size_t frameAtTime(const WalkRecording& recording, double time) noexcept;

}  // namespace foothold
