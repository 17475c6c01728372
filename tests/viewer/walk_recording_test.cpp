// The viewer's recording: a round trip through the file format, what
// runWalk records (and that it records nothing unless asked), and clear
// errors for missing, truncated and corrupt files.
#include "foothold/recording/walk_recording.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "foothold/core/error.hpp"
#include "foothold/harness/walk_run.hpp"
#include "foothold/terrain/terrain_generator.hpp"
#include "foothold/viewer/scene_renderer.hpp"
#include "support/scratch_directory.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;

// Poses and points are stored as float32: this is their round-trip error.
constexpr double kFloatTolerance = 1e-6;

Eigen::Isometry3d randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  pose.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return pose;
}

WalkRecording syntheticRecording() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  WalkRecording r;
  r.frame_rate = 50.0;
  r.planner = "learned";
  r.map_source = "sensor";
  r.shapes.trunk_size = {0.16, 0.08, 0.04};
  r.shapes.link_radius = 0.01;
  for (auto& leg : r.shapes.link_length)
    leg = {0.03, 0.06, 0.08};
  r.shapes.foot_radius = 0.008;
  r.terrain = HeightGrid(GridGeometry{5, 7, 0.01, {0.1, -0.2}});
  for (double& z : r.terrain.values())
    z = 0.05 * u(rng);
  r.certainty.emplace(r.terrain.geometry(), 0.0);
  for (double& c : r.certainty->values())
    c = std::round(5.0 * (u(rng) + 1.0));
  for (int i = 0; i < 3; ++i) {
    RecordedFrame f;
    f.time = 0.02 * i;
    f.bodies.trunk = randomPose(rng);
    for (auto& leg : f.bodies.links)
      for (auto& link : leg)
        link = randomPose(rng);
    for (auto& foot : f.bodies.feet)
      foot = Eigen::Vector3d(u(rng), u(rng), u(rng));
    for (int l = 0; l < kLegCount; ++l) {
      f.contact[static_cast<std::size_t>(l)] = (l + i) % 2 == 0;
      f.contact_point[static_cast<std::size_t>(l)] =
          f.contact[static_cast<std::size_t>(l)]
              ? Eigen::Vector3d(u(rng), u(rng), u(rng))
              : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    }
    r.frames.push_back(f);
  }
  r.stances.push_back({2, 0.1, 0.7, {0.1, 0.2, 0.0}, {0.11, 0.2, 0.001}, 0.25});
  RecordedSearch s;
  s.time = 0.5;
  s.leg = 4;
  s.nominal = {0.12, -0.18};
  s.first = {-1, 2};
  s.size = 3;
  s.q = {1.0f, 2.0f, std::numeric_limits<float>::quiet_NaN(), 0.5f, 0.25f, 3.0f, 4.0f, 5.0f, 6.0f};
  s.exclusion = {0, 0, 1, 0, 0, 6, 0, 0, 0};
  s.chosen = 4;
  r.searches.push_back(s);
  return r;
}

void expectPoseNear(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  EXPECT_LT((a.translation() - b.translation()).norm(), kFloatTolerance);
  EXPECT_LT((a.linear() - b.linear()).norm(), 10 * kFloatTolerance);
}

class RecordingFile : public test_support::ScratchTest {
 protected:
  void writeBytes(const fs::path& path, const std::string& bytes) const {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
  }
  // The error message of loading `bytes` (empty when it loads).
  std::string loadError(const std::string& bytes) const {
    const fs::path path = dir_ / "recording.bin.gz";
    writeBytes(path, bytes);
    try {
      (void)loadWalkRecording(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(RecordingFile, RoundTripKeepsEveryField) {
  const WalkRecording in = syntheticRecording();
  const fs::path path = dir_ / "recording.bin.gz";
  saveWalkRecording(in, path);
  const WalkRecording out = loadWalkRecording(path);
  EXPECT_EQ(out.frame_rate, in.frame_rate);
  EXPECT_EQ(out.planner, "learned");
  EXPECT_EQ(out.map_source, "sensor");
  EXPECT_EQ(out.shapes.trunk_size, in.shapes.trunk_size);
  EXPECT_EQ(out.shapes.link_length, in.shapes.link_length);
  EXPECT_EQ(out.shapes.foot_radius, in.shapes.foot_radius);
  ASSERT_TRUE(out.terrain.geometry().sameAs(in.terrain.geometry()));
  for (std::size_t i = 0; i < in.terrain.values().size(); ++i) {
    EXPECT_NEAR(out.terrain.values()[i], in.terrain.values()[i], kFloatTolerance);
  }
  ASSERT_TRUE(out.certainty.has_value());
  EXPECT_EQ(out.certainty->values()[3], in.certainty->values()[3]);
  ASSERT_EQ(out.frames.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const RecordedFrame& a = in.frames[i];
    const RecordedFrame& b = out.frames[i];
    EXPECT_EQ(a.time, b.time);
    expectPoseNear(a.bodies.trunk, b.bodies.trunk);
    expectPoseNear(a.bodies.links[5][2], b.bodies.links[5][2]);
    EXPECT_LT((a.bodies.feet[3] - b.bodies.feet[3]).norm(), kFloatTolerance);
    EXPECT_EQ(a.contact, b.contact);
    for (std::size_t l = 0; l < kLegCount; ++l) {
      if (a.contact[l]) {
        EXPECT_LT((a.contact_point[l] - b.contact_point[l]).norm(), kFloatTolerance);
      } else {
        EXPECT_TRUE(b.contact_point[l].hasNaN());
      }
    }
  }
  ASSERT_EQ(out.stances.size(), 1u);
  EXPECT_EQ(out.stances[0].leg, 2);
  EXPECT_EQ(out.stances[0].end_time, 0.7);
  EXPECT_NEAR(out.stances[0].last_contact.x(), 0.11, kFloatTolerance);
  EXPECT_NEAR(out.stances[0].slip, 0.25, kFloatTolerance);
  ASSERT_EQ(out.searches.size(), 1u);
  const RecordedSearch& s = out.searches[0];
  EXPECT_EQ(s.leg, 4);
  EXPECT_EQ(s.first, (CellIndex{-1, 2}));
  EXPECT_EQ(s.size, 3);
  EXPECT_EQ(s.chosen, 4);
  EXPECT_TRUE(std::isnan(s.q[2]));
  EXPECT_EQ(s.q[4], 0.25f);
  EXPECT_EQ(s.exclusion, in.searches[0].exclusion);
}

TEST_F(RecordingFile, MissingEmptyAndForeignFilesAreInputErrors) {
  EXPECT_THROW((void)loadWalkRecording(dir_ / "nothing.bin.gz"), InputError);
  EXPECT_NE(loadError("").find("empty"), std::string::npos);
  EXPECT_NE(loadError("this is not gzip at all").find("not valid gzip"), std::string::npos);
}

TEST_F(RecordingFile, TruncatedFilesAreInputErrors) {
  const std::string bytes = encodeWalkRecording(syntheticRecording());
  // Cut inside the gzip stream: at several points, never a crash.
  for (std::size_t keep : {std::size_t{10}, bytes.size() / 3, bytes.size() / 2, bytes.size() - 9}) {
    const std::string error = loadError(bytes.substr(0, keep));
    EXPECT_NE(error.find("truncated"), std::string::npos) << keep << ": " << error;
  }
}

TEST_F(RecordingFile, CorruptContentIsAnInputError) {
  std::string bytes = encodeWalkRecording(syntheticRecording());
  // A flipped byte in the compressed data fails gzip's CRC or inflation.
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5a);
  EXPECT_FALSE(loadError(bytes).empty());
}

// The uncompressed stream of a recording, and back: to corrupt it on purpose.
std::string gunzip(const std::string& bytes) {
  z_stream z{};
  inflateInit2(&z, 15 + 16);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  std::string out(1 << 20, '\0');
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(inflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  inflateEnd(&z);
  return out;
}
std::string gzip(const std::string& raw) {
  z_stream z{};
  deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&z, static_cast<uLong>(raw.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data()));
  z.avail_in = static_cast<uInt>(raw.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

TEST_F(RecordingFile, BadMagicVersionSizesAndTruncatedStreamsAreNamed) {
  const std::string raw = gunzip(encodeWalkRecording(syntheticRecording()));
  ASSERT_EQ(raw.substr(0, 8), "FHWALKRC");
  EXPECT_EQ(loadError(gzip(raw)), "");  // the control: the real thing loads

  std::string magic = raw;
  magic[0] = 'X';
  EXPECT_NE(loadError(gzip(magic)).find("bad magic"), std::string::npos);

  std::string version = raw;
  version[8] = 2;  // little-endian uint32 after the magic
  EXPECT_NE(loadError(gzip(version)).find("format version 2"), std::string::npos);

  // A complete gzip stream of a cut recording.
  for (std::size_t keep : {std::size_t{12}, raw.size() / 2, raw.size() - 1}) {
    const std::string error = loadError(gzip(raw.substr(0, keep)));
    EXPECT_NE(error.find("truncated"), std::string::npos) << keep << ": " << error;
  }

  // The frame count: after the header (magic, version, rate, two strings,
  // sizes), the terrain geometry and values, and the certainty flag and values.
  const std::size_t cells = 5 * 7;
  const std::size_t frames_at = 8 + 4 + 8 + (4 + 7) + (4 + 6) + (3 + 1 + 18 + 1) * 8 +
                                (4 + 4 + 8 + 8 + 8) + cells * 4 + 1 + cells * 4;
  std::string count = raw;
  ASSERT_EQ(static_cast<unsigned char>(count[frames_at]), 3u);
  count[frames_at + 3] = 0x7f;  // about two billion frames
  EXPECT_NE(loadError(gzip(count)).find("frame count"), std::string::npos);

  std::string trailing = raw + "x";
  EXPECT_NE(loadError(gzip(trailing)).find("trailing"), std::string::npos);
}

TEST(WalkRecording, RunWalkRecordsTheSceneOnlyWhenAsked) {
  WalkSetup setup;
  TerrainRequest request;
  request.kind = TerrainKind::kFlat;
  setup.terrain = generateTerrain(request);
  setup.path = parseWalkPath("forward 0.03");
  setup.seed = 3;
  setup.record_trajectory = false;
  const WalkResult plain = runWalk(setup);
  EXPECT_FALSE(plain.recording.has_value());

  setup.record_scene = true;
  int callbacks = 0;
  setup.on_recording_frame = [&callbacks](const WalkRecording& r) {
    ++callbacks;
    EXPECT_EQ(r.frames.size(), static_cast<std::size_t>(callbacks));
  };
  const WalkResult recorded = runWalk(setup);
  ASSERT_TRUE(recorded.recording.has_value());
  const WalkRecording& rec = *recorded.recording;
  // The physics is the same with and without recording.
  EXPECT_EQ(recorded.sim_time, plain.sim_time);
  EXPECT_EQ(recorded.mean_slip, plain.mean_slip);
  EXPECT_EQ(callbacks, static_cast<int>(rec.frames.size()));
  // 50 Hz frames over the whole run.
  EXPECT_NEAR(static_cast<double>(rec.frames.size()), recorded.sim_time * 50.0 + 1.0, 2.0);
  EXPECT_NEAR(rec.frames[1].time - rec.frames[0].time, 0.02, 1e-9);
  EXPECT_NEAR(rec.frames.back().time, recorded.sim_time, 1e-9);
  EXPECT_EQ(rec.stances.size(), recorded.stances.size());
  EXPECT_FALSE(rec.searches.empty());
  for (const RecordedSearch& s : rec.searches) {
    EXPECT_EQ(s.q.size(), static_cast<std::size_t>(s.size * s.size));
    EXPECT_GE(s.chosen, 0) << "flat ground: every search finds its nominal cell";
  }
  EXPECT_TRUE(rec.terrain.geometry().sameAs(setup.terrain.geometry()));
  // The trunk box in the recording is the trunk of the result's end pose.
  const Eigen::Vector3d trunk = rec.frames.back().bodies.trunk.translation();
  EXPECT_GT(trunk.z(), 0.0);
  // Each leg's foot sphere lies at the far end of its tibia capsule.
  const RecordedFrame& f = rec.frames.back();
  for (std::size_t l = 0; l < kLegCount; ++l) {
    const Eigen::Isometry3d& tibia = f.bodies.links[l][2];
    const Eigen::Vector3d tip = tibia * Eigen::Vector3d(0.5 * rec.shapes.link_length[l][2], 0, 0);
    EXPECT_LT((tip - f.bodies.feet[l]).norm(), rec.shapes.foot_radius + 1e-3) << "leg " << l;
  }
}

TEST(WalkRecording, FramesInterpolateBetweenSamples) {
  const WalkRecording r = syntheticRecording();
  const RecordedFrame mid = interpolateFrame(r, 0.01);
  const Eigen::Vector3d expected =
      0.5 * (r.frames[0].bodies.trunk.translation() + r.frames[1].bodies.trunk.translation());
  EXPECT_LT((mid.bodies.trunk.translation() - expected).norm(), 1e-12);
  EXPECT_EQ(frameAtTime(r, -1.0), 0u);
  EXPECT_EQ(frameAtTime(r, 0.03), 1u);
  EXPECT_EQ(frameAtTime(r, 5.0), 2u);
}

}  // namespace
}  // namespace foothold
