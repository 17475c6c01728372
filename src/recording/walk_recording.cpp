#include "foothold/recording/walk_recording.hpp"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the recording format is little-endian; a big-endian reader needs byte swaps");

constexpr char kMagic[8] = {'F', 'H', 'W', 'A', 'L', 'K', 'R', 'C'};
constexpr std::uint32_t kEndMarker = 0x21444e45;  // "END!"
// Largest decompressed recording accepted: guards against a corrupt stream
// that would inflate without end [bytes].
constexpr std::size_t kMaxRecordingBytes = std::size_t{4} << 30;
// Largest search window accepted (cells per side).
constexpr int kMaxWindow = 1001;

// Appends little-endian values to a byte string.
class Writer {
 public:
  template <typename T>
  void put(T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out_.append(bytes, sizeof(T));
  }
  void putF32(double v) { put(static_cast<float>(v)); }
  void putVector(const Eigen::Vector3d& v) {
    for (int k = 0; k < 3; ++k)
      putF32(v[k]);
  }
  void putPose(const Eigen::Isometry3d& pose) {
    putVector(pose.translation());
    const Eigen::Quaterniond q(pose.linear());
    for (double c : {q.w(), q.x(), q.y(), q.z()})
      putF32(c);
  }
  void putString(std::string_view s) {
    put(static_cast<std::uint32_t>(s.size()));
    out_.append(s);
  }
  void putGridValues(const Grid<double>& grid) {
    for (double v : grid.values())
      putF32(v);
  }
  std::string& bytes() noexcept { return out_; }

 private:
  std::string out_;
};

// Reads little-endian values, refusing to read past the end.
class Reader {
 public:
  Reader(std::string_view bytes, std::string_view source) : bytes_(bytes), source_(source) {}

  template <typename T>
  T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  double getF32() { return static_cast<double>(get<float>()); }
  Eigen::Vector3d getVector() {
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k)
      v[k] = getF32();
    return v;
  }
  Eigen::Isometry3d getPose() {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = getVector();
    const double w = getF32(), x = getF32(), y = getF32(), z = getF32();
    Eigen::Quaterniond q(w, x, y, z);
    const double n = q.norm();
    if (!(std::isfinite(n) && n > 0.5 && n < 1.5))
      fail("a body orientation is not a unit quaternion");
    pose.linear() = q.normalized().toRotationMatrix();
    return pose;
  }
  std::string getString() {
    const auto n = get<std::uint32_t>();
    need(n);
    std::string s(bytes_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  /// A count of records of at least `min_record_bytes` each; refuses counts
  /// the remaining bytes cannot hold (a corrupt count never allocates).
  std::size_t getCount(std::size_t min_record_bytes, std::string_view what) {
    const auto n = get<std::uint32_t>();
    if (static_cast<std::size_t>(n) * min_record_bytes > bytes_.size() - pos_) {
      fail("truncated or corrupt: " + std::string(what) + " count " + std::to_string(n) +
           " needs more bytes than remain");
    }
    return n;
  }
  void getGridValues(Grid<double>& grid) {
    need(grid.values().size() * sizeof(float));
    for (double& v : grid.values())
      v = getF32();
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("recording '" + std::string(source_) + "': " + what);
  }
  [[nodiscard]] bool atEnd() const noexcept { return pos_ == bytes_.size(); }

 private:
  void need(std::size_t n) const {
    if (n > bytes_.size() - pos_)
      fail("truncated (ends at byte " + std::to_string(bytes_.size()) + ")");
  }
  std::string_view bytes_;
  std::string_view source_;
  std::size_t pos_ = 0;
};

std::string gzip(const std::string& raw) {
  z_stream z{};
  // 15 + 16: a gzip wrapper (readable by zcat), not a bare zlib stream.
  if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw std::runtime_error("recording: zlib deflateInit2 failed");
  }
  std::string out(deflateBound(&z, static_cast<uLong>(raw.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data()));
  z.avail_in = static_cast<uInt>(raw.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&z, Z_FINISH);
  const std::size_t written = z.total_out;
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw std::runtime_error("recording: zlib deflate failed");
  out.resize(written);
  return out;
}

std::string gunzip(std::string_view bytes, std::string_view source) {
  z_stream z{};
  if (inflateInit2(&z, 15 + 16) != Z_OK)
    throw std::runtime_error("recording: zlib inflateInit2 failed");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  std::string out;
  char buffer[1 << 16];
  int rc = Z_OK;
  while (rc != Z_STREAM_END) {
    z.next_out = reinterpret_cast<Bytef*>(buffer);
    z.avail_out = sizeof buffer;
    rc = inflate(&z, Z_NO_FLUSH);
    if (rc != Z_OK && rc != Z_STREAM_END) {
      inflateEnd(&z);
      const std::string why =
          rc == Z_BUF_ERROR ? "the gzip stream is truncated" : "not valid gzip data";
      throw InputError("recording '" + std::string(source) + "': " + why);
    }
    out.append(buffer, sizeof buffer - z.avail_out);
    if (out.size() > kMaxRecordingBytes) {
      inflateEnd(&z);
      throw InputError("recording '" + std::string(source) + "': inflates beyond 4 GiB");
    }
  }
  inflateEnd(&z);
  return out;
}

}  // namespace

std::string encodeWalkRecording(const WalkRecording& r) {
  Writer w;
  w.bytes().append(kMagic, sizeof kMagic);
  w.put(kWalkRecordingVersion);
  w.put(r.frame_rate);
  w.putString(r.planner);
  w.putString(r.map_source);
  for (int k = 0; k < 3; ++k)
    w.put(r.shapes.trunk_size[k]);
  w.put(r.shapes.link_radius);
  for (const auto& leg : r.shapes.link_length) {
    for (double length : leg)
      w.put(length);
  }
  w.put(r.shapes.foot_radius);

  const GridGeometry& g = r.terrain.geometry();
  w.put(static_cast<std::int32_t>(g.rows));
  w.put(static_cast<std::int32_t>(g.cols));
  w.put(g.resolution);
  w.put(g.origin.x());
  w.put(g.origin.y());
  w.putGridValues(r.terrain);
  const bool has_certainty = r.certainty.has_value() && r.certainty->geometry().sameAs(g);
  w.put(static_cast<std::uint8_t>(has_certainty ? 1 : 0));
  if (has_certainty) w.putGridValues(*r.certainty);

  w.put(static_cast<std::uint32_t>(r.frames.size()));
  for (const RecordedFrame& f : r.frames) {
    w.put(f.time);
    w.putPose(f.bodies.trunk);
    for (const auto& leg : f.bodies.links) {
      for (const Eigen::Isometry3d& link : leg)
        w.putPose(link);
    }
    for (const Eigen::Vector3d& foot : f.bodies.feet)
      w.putVector(foot);
    std::uint8_t mask = 0;
    for (int l = 0; l < kLegCount; ++l) {
      if (f.contact[static_cast<std::size_t>(l)]) mask |= static_cast<std::uint8_t>(1u << l);
    }
    w.put(mask);
    for (const Eigen::Vector3d& p : f.contact_point)
      w.putVector(p);
  }

  w.put(static_cast<std::uint32_t>(r.stances.size()));
  for (const RecordedStance& s : r.stances) {
    w.put(static_cast<std::uint8_t>(s.leg));
    w.put(s.start_time);
    w.put(s.end_time);
    w.putVector(s.first_contact);
    w.putVector(s.last_contact);
    w.putF32(s.slip);
  }

  w.put(static_cast<std::uint32_t>(r.searches.size()));
  for (const RecordedSearch& s : r.searches) {
    w.put(s.time);
    w.put(static_cast<std::uint8_t>(s.leg));
    w.put(s.nominal.x());
    w.put(s.nominal.y());
    w.put(static_cast<std::int32_t>(s.first.row));
    w.put(static_cast<std::int32_t>(s.first.col));
    w.put(static_cast<std::int32_t>(s.size));
    w.put(static_cast<std::int32_t>(s.chosen));
    const auto cells = static_cast<std::size_t>(s.size) * static_cast<std::size_t>(s.size);
    for (std::size_t i = 0; i < cells; ++i)
      w.put(i < s.q.size() ? s.q[i] : std::numeric_limits<float>::quiet_NaN());
    for (std::size_t i = 0; i < cells; ++i)
      w.put(i < s.exclusion.size() ? s.exclusion[i] : std::uint8_t{0});
  }
  w.put(kEndMarker);
  return gzip(w.bytes());
}

WalkRecording decodeWalkRecording(std::string_view bytes, std::string_view source) {
  const std::string raw = gunzip(bytes, source);
  Reader in(raw, source);
  if (raw.size() < sizeof kMagic || std::memcmp(raw.data(), kMagic, sizeof kMagic) != 0) {
    in.fail("not a foothold walk recording (bad magic)");
  }
  for (std::size_t i = 0; i < sizeof kMagic; ++i)
    (void)in.get<char>();
  const auto version = in.get<std::uint32_t>();
  if (version != kWalkRecordingVersion) {
    in.fail("format version " + std::to_string(version) + ", this build reads version " +
            std::to_string(kWalkRecordingVersion));
  }
  WalkRecording r;
  r.frame_rate = in.get<double>();
  if (!(std::isfinite(r.frame_rate) && r.frame_rate > 0.0)) in.fail("frame rate must be > 0");
  r.planner = in.getString();
  r.map_source = in.getString();
  for (int k = 0; k < 3; ++k)
    r.shapes.trunk_size[k] = in.get<double>();
  r.shapes.link_radius = in.get<double>();
  for (auto& leg : r.shapes.link_length) {
    for (double& length : leg)
      length = in.get<double>();
  }
  r.shapes.foot_radius = in.get<double>();
  if (!(r.shapes.trunk_size.allFinite() && (r.shapes.trunk_size.array() > 0.0).all() &&
        r.shapes.link_radius > 0.0 && r.shapes.foot_radius > 0.0)) {
    in.fail("body sizes must be finite and > 0");
  }

  GridGeometry g;
  g.rows = in.get<std::int32_t>();
  g.cols = in.get<std::int32_t>();
  g.resolution = in.get<double>();
  g.origin.x() = in.get<double>();
  g.origin.y() = in.get<double>();
  try {
    g.validate();
  } catch (const InputError& e) {
    in.fail(std::string("terrain geometry: ") + e.what());
  }
  r.terrain = HeightGrid(g);
  in.getGridValues(r.terrain);
  const auto has_certainty = in.get<std::uint8_t>();
  if (has_certainty > 1) in.fail("certainty flag must be 0 or 1");
  if (has_certainty == 1) {
    r.certainty.emplace(g);
    in.getGridValues(*r.certainty);
  }

  // Bytes per record: lower bounds for the count checks.
  constexpr std::size_t kFrameBytes = 8 + 19 * 28 + 6 * 12 + 1 + 6 * 12;
  const std::size_t frames = in.getCount(kFrameBytes, "frame");
  r.frames.resize(frames);
  for (RecordedFrame& f : r.frames) {
    f.time = in.get<double>();
    f.bodies.trunk = in.getPose();
    for (auto& leg : f.bodies.links) {
      for (Eigen::Isometry3d& link : leg)
        link = in.getPose();
    }
    for (Eigen::Vector3d& foot : f.bodies.feet)
      foot = in.getVector();
    const auto mask = in.get<std::uint8_t>();
    for (int l = 0; l < kLegCount; ++l)
      f.contact[static_cast<std::size_t>(l)] = (mask >> l) & 1u;
    for (Eigen::Vector3d& p : f.contact_point)
      p = in.getVector();
  }
  for (std::size_t i = 1; i < r.frames.size(); ++i) {
    if (!(r.frames[i].time >= r.frames[i - 1].time)) in.fail("frame times are not in order");
  }

  const std::size_t stances = in.getCount(1 + 16 + 24 + 4, "stance");
  r.stances.resize(stances);
  for (RecordedStance& s : r.stances) {
    s.leg = in.get<std::uint8_t>();
    if (s.leg >= kLegCount) in.fail("stance leg " + std::to_string(s.leg) + " out of range");
    s.start_time = in.get<double>();
    s.end_time = in.get<double>();
    s.first_contact = in.getVector();
    s.last_contact = in.getVector();
    s.slip = in.getF32();
  }

  const std::size_t searches = in.getCount(8 + 1 + 16 + 16, "search");
  r.searches.resize(searches);
  for (RecordedSearch& s : r.searches) {
    s.time = in.get<double>();
    s.leg = in.get<std::uint8_t>();
    if (s.leg >= kLegCount) in.fail("search leg " + std::to_string(s.leg) + " out of range");
    s.nominal.x() = in.get<double>();
    s.nominal.y() = in.get<double>();
    s.first.row = in.get<std::int32_t>();
    s.first.col = in.get<std::int32_t>();
    s.size = in.get<std::int32_t>();
    s.chosen = in.get<std::int32_t>();
    if (s.size < 1 || s.size > kMaxWindow) in.fail("search window size " + std::to_string(s.size));
    const auto cells = static_cast<std::size_t>(s.size) * static_cast<std::size_t>(s.size);
    if (s.chosen < -1 || s.chosen >= static_cast<int>(cells)) {
      in.fail("chosen cell " + std::to_string(s.chosen) + " outside the window");
    }
    s.q.resize(cells);
    for (float& q : s.q)
      q = in.get<float>();
    s.exclusion.resize(cells);
    for (std::uint8_t& e : s.exclusion)
      e = in.get<std::uint8_t>();
  }
  if (in.get<std::uint32_t>() != kEndMarker) in.fail("missing end marker (corrupt)");
  if (!in.atEnd()) in.fail("trailing bytes after the end marker");
  return r;
}

void saveWalkRecording(const WalkRecording& recording, const std::filesystem::path& path) {
  writeFileAtomically(path, encodeWalkRecording(recording));
}

WalkRecording loadWalkRecording(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("recording '" + path.string() + "': cannot open (missing?)");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) throw InputError("recording '" + path.string() + "': empty file");
  return decodeWalkRecording(bytes, path.string());
}

std::size_t frameAtTime(const WalkRecording& recording, double time) noexcept {
  const auto& f = recording.frames;
  const auto it =
      std::upper_bound(f.begin(), f.end(), time,
                       [](double t, const RecordedFrame& frame) { return t < frame.time; });
  return it == f.begin() ? 0 : static_cast<std::size_t>(it - f.begin()) - 1;
}

}  // namespace foothold
