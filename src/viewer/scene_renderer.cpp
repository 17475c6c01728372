#include "foothold/viewer/scene_renderer.hpp"

#include <epoxy/gl.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "foothold/core/error.hpp"
#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/selection/exclusion_reason.hpp"

namespace foothold {
namespace {

// Colours of the scene (linear RGB). The robot's are saturated so that a
// test can find them in an image: orange trunk, blue legs.
const Eigen::Vector3f kClearColour(0.70f, 0.78f, 0.86f);
const Eigen::Vector3f kTrunkColour(0.95f, 0.50f, 0.10f);
const Eigen::Vector3f kLegColour(0.15f, 0.35f, 0.90f);
const Eigen::Vector3f kFootColour(0.12f, 0.12f, 0.14f);
const Eigen::Vector3f kContactColour(0.90f, 0.08f, 0.08f);
const Eigen::Vector3f kSlipColour(1.00f, 0.85f, 0.00f);
const Eigen::Vector3f kPathColour(0.80f, 0.10f, 0.80f);
const Eigen::Vector3f kChosenColour(1.0f, 1.0f, 1.0f);
const Eigen::Vector3f kExcludedColour(0.35f, 0.06f, 0.06f);
const Eigen::Vector3f kUnscoredColour(0.80f, 0.80f, 0.80f);
const Eigen::Vector3f kUnknownColour(0.45f, 0.45f, 0.45f);

// Overlays float this far above the terrain so they do not z-fight with it [m].
constexpr float kOverlayLift = 0.002f;
constexpr float kPathHalfWidth = 0.002f;      // [m]
constexpr float kContactRadius = 0.004f;      // [m]
constexpr float kArrowShaftRadius = 0.0015f;  // [m]
constexpr float kArrowHeadRadius = 0.0035f;   // [m]
constexpr float kCheckerSize = 0.1f;          // terrain checker squares [m]
constexpr int kChunkCells = 32;               // terrain chunk side [cells]
constexpr std::size_t kLodLevels = 4;         // strides 1, 2, 4, 8
// A chunk is drawn at the coarsest stride whose cells still project to at
// most this many pixels [px].
constexpr double kMaxCellPixels = 2.0;

const char* const kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_colour;
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform vec3 u_colour;
uniform int u_vertex_colour;
out vec3 v_normal;
out vec3 v_colour;
out vec3 v_world;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  gl_Position = u_view_proj * world;
  v_world = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  v_colour = u_vertex_colour != 0 ? a_colour : u_colour;
}
)";

const char* const kFragmentShader = R"(#version 330 core
in vec3 v_normal;
in vec3 v_colour;
in vec3 v_world;
uniform vec3 u_light_dir;
uniform float u_ambient;
uniform float u_checker;
out vec4 frag_colour;
void main() {
  float diffuse = max(dot(normalize(v_normal), u_light_dir), 0.0);
  vec3 colour = v_colour * (u_ambient + (1.0 - u_ambient) * diffuse);
  if (u_checker > 0.0) {
    vec2 square = floor(v_world.xy / u_checker);
    if (mod(square.x + square.y, 2.0) > 0.5) colour *= 0.92;
  }
  frag_colour = vec4(colour, 1.0);
}
)";

GLuint compileShader(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("viewer: shader does not compile: ") + log);
  }
  return shader;
}

// A vertex: position, normal, colour (9 floats).
struct Vertex {
  float p[3];
  float n[3];
  float c[3];
};

Vertex vertex(const Eigen::Vector3f& p, const Eigen::Vector3f& n,
              const Eigen::Vector3f& c = Eigen::Vector3f::Zero()) {
  return Vertex{{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}, {c.x(), c.y(), c.z()}};
}

// One indexed triangle mesh on the GPU.
struct Mesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
  GLenum mode = GL_TRIANGLES;

  void upload(const std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices,
              GLenum usage = GL_STATIC_DRAW) {
    if (vao == 0) {
      glGenVertexArrays(1, &vao);
      glGenBuffers(1, &vbo);
      glGenBuffers(1, &ebo);
      glBindVertexArray(vao);
      glBindBuffer(GL_ARRAY_BUFFER, vbo);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
      for (GLuint a = 0; a < 3; ++a) {
        glEnableVertexAttribArray(a);
        glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                              reinterpret_cast<const void*>(a * 3 * sizeof(float)));
      }
    }
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                 vertices.data(), usage);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 usage);
    count = static_cast<GLsizei>(indices.size());
  }
  void draw() const {
    if (count == 0) return;
    glBindVertexArray(vao);
    glDrawElements(mode, count, GL_UNSIGNED_INT, nullptr);
  }
  void release() {
    if (vao != 0) {
      glDeleteBuffers(1, &vbo);
      glDeleteBuffers(1, &ebo);
      glDeleteVertexArrays(1, &vao);
    }
    vao = vbo = ebo = 0;
  }
};

// Appends a quad (a, b, c, d counter-clockwise) to a vertex/index list.
void addQuad(std::vector<Vertex>& v, std::vector<std::uint32_t>& idx, const Eigen::Vector3f& a,
             const Eigen::Vector3f& b, const Eigen::Vector3f& c, const Eigen::Vector3f& d,
             const Eigen::Vector3f& n, const Eigen::Vector3f& colour) {
  const auto base = static_cast<std::uint32_t>(v.size());
  for (const Eigen::Vector3f* p : {&a, &b, &c, &d})
    v.push_back(vertex(*p, n, colour));
  for (std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u})
    idx.push_back(base + k);
}

// Unit meshes, scaled by the model matrix.
void buildBox(Mesh& mesh) {
  std::vector<Vertex> v;
  std::vector<std::uint32_t> idx;
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = sign;
      const Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3) * 0.5f;
      const Eigen::Vector3f w = Eigen::Vector3f::Unit((axis + 2) % 3) * 0.5f * sign;
      const Eigen::Vector3f c = n * 0.5f;
      addQuad(v, idx, c - u - w, c + u - w, c + u + w, c - u + w, n, Eigen::Vector3f::Zero());
    }
  }
  mesh.upload(v, idx);
}

void buildSphere(Mesh& mesh, int slices, int stacks) {
  std::vector<Vertex> v;
  std::vector<std::uint32_t> idx;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = std::numbers::pi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / slices;
      const Eigen::Vector3f p(static_cast<float>(std::sin(theta) * std::cos(phi)),
                              static_cast<float>(std::sin(theta) * std::sin(phi)),
                              static_cast<float>(std::cos(theta)));
      v.push_back(vertex(p, p));
    }
  }
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const auto a = static_cast<std::uint32_t>(i * (slices + 1) + j);
      const auto b = a + static_cast<std::uint32_t>(slices + 1);
      for (std::uint32_t k : {a, b, a + 1, a + 1, b, b + 1})
        idx.push_back(k);
    }
  }
  mesh.upload(v, idx);
}

// Cylinder side along x in [-0.5, 0.5], radius 1 (the caps are the spheres
// of a capsule). With `cone`, a cone along x in [0, 1] with its base disc.
void buildRound(Mesh& mesh, int slices, bool cone) {
  std::vector<Vertex> v;
  std::vector<std::uint32_t> idx;
  for (int j = 0; j <= slices; ++j) {
    const double phi = 2.0 * std::numbers::pi * j / slices;
    const float cy = static_cast<float>(std::cos(phi)), sz = static_cast<float>(std::sin(phi));
    if (cone) {
      // Slant normal of a cone of height 1 and radius 1.
      const Eigen::Vector3f n = Eigen::Vector3f(1.0f, cy, sz).normalized();
      v.push_back(vertex({0.0f, cy, sz}, n));
      v.push_back(vertex({1.0f, 0.0f, 0.0f}, n));
    } else {
      const Eigen::Vector3f n(0.0f, cy, sz);
      v.push_back(vertex({-0.5f, cy, sz}, n));
      v.push_back(vertex({0.5f, cy, sz}, n));
    }
  }
  for (int j = 0; j < slices; ++j) {
    const auto a = static_cast<std::uint32_t>(2 * j);
    for (std::uint32_t k : {a, a + 2, a + 1, a + 1, a + 2, a + 3})
      idx.push_back(k);
  }
  if (cone) {
    const auto centre = static_cast<std::uint32_t>(v.size());
    v.push_back(vertex({0.0f, 0.0f, 0.0f}, -Eigen::Vector3f::UnitX()));
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / slices;
      v.push_back(
          vertex({0.0f, static_cast<float>(std::cos(phi)), static_cast<float>(std::sin(phi))},
                 -Eigen::Vector3f::UnitX()));
    }
    for (int j = 0; j < slices; ++j) {
      for (std::uint32_t k : {centre, centre + 2 + static_cast<std::uint32_t>(j),
                              centre + 1 + static_cast<std::uint32_t>(j)})
        idx.push_back(k);
    }
  }
  mesh.upload(v, idx);
}

// A piecewise-linear colour ramp over [0, 1].
Eigen::Vector3f ramp(const std::vector<Eigen::Vector3f>& stops, double t) {
  if (!std::isfinite(t)) return kUnknownColour;
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(stops.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(t), stops.size() - 2);
  const auto f = static_cast<float>(t - static_cast<double>(i));
  return stops[i] * (1.0f - f) + stops[i + 1] * f;
}

const std::vector<Eigen::Vector3f>& terrainRamp() {
  static const std::vector<Eigen::Vector3f> stops = {
      {0.20f, 0.42f, 0.22f}, {0.52f, 0.56f, 0.30f}, {0.78f, 0.71f, 0.52f}, {0.93f, 0.91f, 0.86f}};
  return stops;
}
const std::vector<Eigen::Vector3f>& viridis() {
  static const std::vector<Eigen::Vector3f> stops = {{0.267f, 0.005f, 0.329f},
                                                     {0.229f, 0.322f, 0.546f},
                                                     {0.128f, 0.567f, 0.551f},
                                                     {0.369f, 0.789f, 0.383f},
                                                     {0.993f, 0.906f, 0.144f}};
  return stops;
}
const std::vector<Eigen::Vector3f>& diverging() {
  static const std::vector<Eigen::Vector3f> stops = {
      {0.23f, 0.30f, 0.75f}, {0.87f, 0.87f, 0.87f}, {0.71f, 0.02f, 0.15f}};
  return stops;
}

// The value below which `fraction` of the finite values lie (a robust range
// end: single spikes do not wash a layer out).
double quantile(std::vector<double> values, double fraction) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double x) { return !std::isfinite(x); }),
      values.end());
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto k = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

// Model matrix and its normal matrix for a unit mesh scaled by `scale` in
// the frame (rotation, translation).
struct Placement {
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  Eigen::Matrix3f normal = Eigen::Matrix3f::Identity();
};
Placement place(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
                const Eigen::Vector3d& scale) {
  Placement p;
  const Eigen::Matrix3f r = rotation.cast<float>();
  const Eigen::Vector3f s = scale.cast<float>();
  p.model.topLeftCorner<3, 3>() = r * s.asDiagonal();
  p.model.topRightCorner<3, 1>() = translation.cast<float>();
  p.normal = r * s.cwiseInverse().asDiagonal();
  return p;
}

// A rotation whose x axis is `direction` (unit).
Eigen::Matrix3d frameAlong(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d x = direction.normalized();
  const Eigen::Vector3d reference =
      std::abs(x.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d y = reference.cross(x).normalized();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = x.cross(y);
  return r;
}

}  // namespace

std::string_view toString(ColourLayer layer) noexcept {
  switch (layer) {
    case ColourLayer::kHeight:
      return "height";
    case ColourLayer::kCertainty:
      return "certainty";
    case ColourLayer::kK1:
      return "K1";
    case ColourLayer::kK2:
      return "K2";
    case ColourLayer::kK3:
      return "K3";
  }
  return "?";
}

ColourLayer parseColourLayer(std::string_view text) {
  for (ColourLayer layer : kColourLayers) {
    if (text == toString(layer)) return layer;
  }
  throw InputError("layer: '" + std::string(text) +
                   "' is not one of height, certainty, K1, K2, K3");
}

RecordedFrame interpolateFrame(const WalkRecording& recording, double time) {
  if (recording.frames.empty()) throw InputError("recording: no frames");
  const std::size_t i = frameAtTime(recording, time);
  const RecordedFrame& a = recording.frames[i];
  if (i + 1 >= recording.frames.size() || time <= a.time) return a;
  const RecordedFrame& b = recording.frames[i + 1];
  const double span = b.time - a.time;
  const double f = span > 0.0 ? std::clamp((time - a.time) / span, 0.0, 1.0) : 0.0;
  auto mix = [f](const Eigen::Isometry3d& p, const Eigen::Isometry3d& q) {
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.translation() = (1.0 - f) * p.translation() + f * q.translation();
    out.linear() =
        Eigen::Quaterniond(p.linear()).slerp(f, Eigen::Quaterniond(q.linear())).toRotationMatrix();
    return out;
  };
  RecordedFrame out = a;
  out.time = time;
  out.bodies.trunk = mix(a.bodies.trunk, b.bodies.trunk);
  for (std::size_t l = 0; l < kLegCount; ++l) {
    for (std::size_t j = 0; j < 3; ++j)
      out.bodies.links[l][j] = mix(a.bodies.links[l][j], b.bodies.links[l][j]);
    out.bodies.feet[l] = (1.0 - f) * a.bodies.feet[l] + f * b.bodies.feet[l];
  }
  return out;
}

struct SceneRenderer::GpuScene {
  GLuint program = 0;
  GLint u_view_proj = -1, u_model = -1, u_normal_matrix = -1, u_colour = -1, u_vertex_colour = -1,
        u_light_dir = -1, u_ambient = -1, u_checker = -1;
  Mesh terrain, box, sphere, cylinder, cone, overlay;
  GridGeometry geometry;
  HeightGrid heights;
  std::vector<Vertex> terrain_vertices;  // the grid, then its lowered skirt copy
  std::vector<std::uint32_t> terrain_indices;
  // The terrain in square chunks, each with an index range per level of
  // detail (stride 1, 2, 4, 8 cells): distant chunks are drawn coarser and
  // chunks outside the view not at all, since the triangle count, not the
  // pixels, bounds a software renderer on a 400 × 400 grid.
  struct Chunk {
    Eigen::Vector3f lo, hi;  // bounding box [m]
    std::array<std::uint32_t, kLodLevels> first{}, count{};
  };
  std::vector<Chunk> chunks;
  // Per-vertex colour of each layer, computed once.
  std::array<std::vector<Eigen::Vector3f>, kColourLayers.size()> layer_colours;
  std::array<bool, kColourLayers.size()> has_layer{};
  ColourLayer uploaded = ColourLayer::kHeight;
  std::vector<Vertex> scratch_vertices;
  std::vector<std::uint32_t> scratch_indices;

  void setColour(const Eigen::Vector3f& c) const { glUniform3f(u_colour, c.x(), c.y(), c.z()); }
  void setPlacement(const Placement& p) const {
    glUniformMatrix4fv(u_model, 1, GL_FALSE, p.model.data());
    glUniformMatrix3fv(u_normal_matrix, 1, GL_FALSE, p.normal.data());
  }
  void drawMesh(const Mesh& mesh, const Placement& p, const Eigen::Vector3f& colour) const {
    setPlacement(p);
    setColour(colour);
    mesh.draw();
  }
  void drawCapsule(const Eigen::Isometry3d& pose, double length, double radius,
                   const Eigen::Vector3f& colour) const {
    drawMesh(cylinder, place(pose.linear(), pose.translation(), {length, radius, radius}), colour);
    for (double end : {-0.5, 0.5}) {
      const Eigen::Vector3d c = pose * Eigen::Vector3d(end * length, 0.0, 0.0);
      drawMesh(sphere, place(pose.linear(), c, Eigen::Vector3d::Constant(radius)), colour);
    }
  }
  double heightAt(const Eigen::Vector2d& xy) const {
    const auto cell = cellContaining(geometry, xy);
    return cell ? heights(*cell) : 0.0;
  }

  void buildTerrain(const WalkRecording& recording);
  void buildChunks(std::size_t n_grid);
  void drawTerrain(const OrbitCamera& camera, const Eigen::Matrix4f& view_proj,
                   int height_px) const;
  void uploadColours(ColourLayer layer);
  void buildOverlay(const WalkRecording& recording, double time, const SceneLayers& layers);
};

void SceneRenderer::GpuScene::buildTerrain(const WalkRecording& recording) {
  heights = recording.terrain;
  geometry = heights.geometry();
  const int rows = geometry.rows, cols = geometry.cols;
  const double res = geometry.resolution;
  terrain_vertices.resize(geometry.cellCount());
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const Eigen::Vector2d xy = cellCentre(geometry, {r, c});
      auto h = [&](int rr, int cc) {
        rr = std::clamp(rr, 0, rows - 1);
        cc = std::clamp(cc, 0, cols - 1);
        const double z = heights({rr, cc});
        return std::isfinite(z) ? z : 0.0;
      };
      // Central differences; one-sided at the border.
      const double dzdx = (h(r, c + 1) - h(r, c - 1)) /
                          (res * (std::min(c + 1, cols - 1) - std::max(c - 1, 0) + 1e-12));
      const double dzdy = (h(r + 1, c) - h(r - 1, c)) /
                          (res * (std::min(r + 1, rows - 1) - std::max(r - 1, 0) + 1e-12));
      const Eigen::Vector3f n = Eigen::Vector3d(-dzdx, -dzdy, 1.0).normalized().cast<float>();
      terrain_vertices[static_cast<std::size_t>(r) * cols + c] =
          vertex(Eigen::Vector3d(xy.x(), xy.y(), h(r, c)).cast<float>(), n);
    }
  }
  // Skirts: a copy of every vertex lowered below the terrain, so that a chunk
  // drawn coarser than its neighbour shows no crack along their common edge.
  double zlo = std::numeric_limits<double>::infinity(), zhi = -zlo;
  for (const Vertex& v : terrain_vertices) {
    zlo = std::min(zlo, static_cast<double>(v.p[2]));
    zhi = std::max(zhi, static_cast<double>(v.p[2]));
  }
  const auto skirt = static_cast<float>(0.25 * (zhi - zlo) + 0.005);
  const std::size_t n_grid = terrain_vertices.size();
  terrain_vertices.resize(2 * n_grid);
  for (std::size_t i = 0; i < n_grid; ++i) {
    terrain_vertices[n_grid + i] = terrain_vertices[i];
    terrain_vertices[n_grid + i].p[2] -= skirt;
  }
  buildChunks(n_grid);
  // The colour layers.
  const std::size_t n = geometry.cellCount();
  const auto hv = heights.values();
  double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for (double z : hv) {
    if (std::isfinite(z)) {
      zmin = std::min(zmin, z);
      zmax = std::max(zmax, z);
    }
  }
  auto fill = [&](ColourLayer layer, auto colourOf) {
    auto& out = layer_colours[static_cast<std::size_t>(layer)];
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      out[i] = colourOf(i);
    has_layer[static_cast<std::size_t>(layer)] = true;
  };
  const double zspan = zmax - zmin;
  fill(ColourLayer::kHeight, [&](std::size_t i) {
    return ramp(terrainRamp(), zspan > 1e-9 ? (hv[i] - zmin) / zspan : 0.35);
  });
  if (recording.certainty) {
    const auto cv = recording.certainty->values();
    double cmax = 0.0;
    for (double c : cv)
      if (std::isfinite(c)) cmax = std::max(cmax, c);
    fill(ColourLayer::kCertainty, [&](std::size_t i) {
      return cv[i] > 0.0 ? ramp(viridis(), cmax > 0.0 ? cv[i] / cmax : 0.0) : kUnknownColour;
    });
  }
  CoefficientMaps k;
  computeMapCoefficients(heights, -Eigen::Vector3d::UnitZ(), Eigen::Vector2d::Zero(), k);
  const auto k1 = k.k1.values(), k2 = k.k2.values(), k3 = k.k3.values();
  std::vector<double> abs_k1(k1.size());
  std::transform(k1.begin(), k1.end(), abs_k1.begin(), [](double x) { return std::abs(x); });
  const double k1_range = std::max(quantile(abs_k1, 0.98), 1e-4);
  const double k2_range = std::max(quantile({k2.begin(), k2.end()}, 0.98), 1e-4);
  fill(ColourLayer::kK1,
       [&](std::size_t i) { return ramp(diverging(), 0.5 + 0.5 * k1[i] / k1_range); });
  fill(ColourLayer::kK2, [&](std::size_t i) { return ramp(viridis(), k2[i] / k2_range); });
  // K3 is π on level ground; the colour shows the tilt π − K3 (up to 45°).
  fill(ColourLayer::kK3, [&](std::size_t i) {
    return ramp(viridis(), (std::numbers::pi - k3[i]) / (0.25 * std::numbers::pi));
  });
  uploadColours(ColourLayer::kHeight);
}

void SceneRenderer::GpuScene::buildChunks(std::size_t n_grid) {
  const int rows = geometry.rows, cols = geometry.cols;
  terrain_indices.clear();
  chunks.clear();
  auto lattice = [](int from, int to, int stride) {
    std::vector<int> at;
    for (int k = from; k < to; k += stride)
      at.push_back(k);
    at.push_back(to);
    return at;
  };
  for (int r0 = 0; r0 + 1 < rows; r0 += kChunkCells) {
    for (int c0 = 0; c0 + 1 < cols; c0 += kChunkCells) {
      const int r1 = std::min(r0 + kChunkCells, rows - 1);
      const int c1 = std::min(c0 + kChunkCells, cols - 1);
      Chunk chunk;
      chunk.lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
      chunk.hi = -chunk.lo;
      for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
          const Vertex& v = terrain_vertices[static_cast<std::size_t>(r) * cols + c];
          const Eigen::Vector3f p(v.p[0], v.p[1], v.p[2]);
          chunk.lo = chunk.lo.cwiseMin(p);
          chunk.hi = chunk.hi.cwiseMax(p);
        }
      }
      for (std::size_t level = 0; level < kLodLevels; ++level) {
        const int stride = 1 << level;
        const std::vector<int> rs = lattice(r0, r1, stride);
        const std::vector<int> cs = lattice(c0, c1, stride);
        chunk.first[level] = static_cast<std::uint32_t>(terrain_indices.size());
        auto at = [cols](int r, int c) { return static_cast<std::uint32_t>(r * cols + c); };
        for (std::size_t i = 0; i + 1 < rs.size(); ++i) {
          for (std::size_t j = 0; j + 1 < cs.size(); ++j) {
            const std::uint32_t a = at(rs[i], cs[j]), b = at(rs[i], cs[j + 1]);
            const std::uint32_t c = at(rs[i + 1], cs[j + 1]), d = at(rs[i + 1], cs[j]);
            for (std::uint32_t k : {a, b, c, a, c, d})
              terrain_indices.push_back(k);
          }
        }
        // The skirt around the chunk's border.
        auto skirt = [&](std::uint32_t a, std::uint32_t b) {
          const auto la = static_cast<std::uint32_t>(a + n_grid);
          const auto lb = static_cast<std::uint32_t>(b + n_grid);
          for (std::uint32_t k : {a, b, lb, a, lb, la})
            terrain_indices.push_back(k);
        };
        for (std::size_t j = 0; j + 1 < cs.size(); ++j) {
          skirt(at(r0, cs[j]), at(r0, cs[j + 1]));
          skirt(at(r1, cs[j]), at(r1, cs[j + 1]));
        }
        for (std::size_t i = 0; i + 1 < rs.size(); ++i) {
          skirt(at(rs[i], c0), at(rs[i + 1], c0));
          skirt(at(rs[i], c1), at(rs[i + 1], c1));
        }
        chunk.count[level] =
            static_cast<std::uint32_t>(terrain_indices.size()) - chunk.first[level];
      }
      chunks.push_back(chunk);
    }
  }
}

void SceneRenderer::GpuScene::drawTerrain(const OrbitCamera& camera,
                                          const Eigen::Matrix4f& view_proj, int height_px) const {
  glBindVertexArray(terrain.vao);
  const Eigen::Vector3f eye = camera.eye().cast<float>();
  // Pixels per metre at unit distance.
  const double focal = 0.5 * height_px / std::tan(0.5 * camera.fov_y);
  for (const Chunk& chunk : chunks) {
    // Outside the view when all eight corners lie beyond one clip plane.
    std::array<int, 6> outside{};
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector4f corner((k & 1) ? chunk.hi.x() : chunk.lo.x(),
                                   (k & 2) ? chunk.hi.y() : chunk.lo.y(),
                                   (k & 4) ? chunk.hi.z() : chunk.lo.z(), 1.0f);
      const Eigen::Vector4f clip = view_proj * corner;
      for (int axis = 0; axis < 3; ++axis) {
        if (clip[axis] < -clip.w()) ++outside[static_cast<std::size_t>(2 * axis)];
        if (clip[axis] > clip.w()) ++outside[static_cast<std::size_t>(2 * axis + 1)];
      }
    }
    if (std::find(outside.begin(), outside.end(), 8) != outside.end()) continue;
    const float distance = (eye.cwiseMax(chunk.lo).cwiseMin(chunk.hi) - eye).norm();
    const double cell_px = geometry.resolution * focal / std::max(distance, 1e-3f);
    std::size_t level = 0;
    while (level + 1 < kLodLevels && cell_px * static_cast<double>(2 << level) <= kMaxCellPixels)
      ++level;
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(chunk.count[level]), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(static_cast<std::uintptr_t>(chunk.first[level]) *
                                                 sizeof(std::uint32_t)));
  }
}

void SceneRenderer::GpuScene::uploadColours(ColourLayer layer) {
  const auto& colours = layer_colours[static_cast<std::size_t>(layer)];
  for (std::size_t i = 0; i < terrain_vertices.size(); ++i) {
    const Eigen::Vector3f& c = colours[i % colours.size()];  // the skirt copy too
    terrain_vertices[i].c[0] = c.x();
    terrain_vertices[i].c[1] = c.y();
    terrain_vertices[i].c[2] = c.z();
  }
  terrain.upload(terrain_vertices, terrain_indices);
  uploaded = layer;
}

void SceneRenderer::GpuScene::buildOverlay(const WalkRecording& recording, double time,
                                           const SceneLayers& layers) {
  std::vector<Vertex>& v = scratch_vertices;
  std::vector<std::uint32_t>& idx = scratch_indices;
  v.clear();
  idx.clear();
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  if (layers.q_windows) {
    // The last search of each leg at or before `time`.
    std::array<const RecordedSearch*, kLegCount> last{};
    for (const RecordedSearch& s : recording.searches) {
      if (s.time > time) break;
      last[static_cast<std::size_t>(s.leg)] = &s;
    }
    const auto half = static_cast<float>(0.45 * geometry.resolution);
    for (const RecordedSearch* s : last) {
      if (s == nullptr) continue;
      const int cells = s->size * s->size;
      float qmin = std::numeric_limits<float>::infinity(), qmax = -qmin;
      for (int i = 0; i < cells; ++i) {
        const auto is = static_cast<std::size_t>(i);
        if (s->exclusion[is] == 0 && std::isfinite(s->q[is])) {
          qmin = std::min(qmin, s->q[is]);
          qmax = std::max(qmax, s->q[is]);
        }
      }
      for (int i = 0; i < cells; ++i) {
        const auto is = static_cast<std::size_t>(i);
        const auto reason = static_cast<ExclusionReason>(s->exclusion[is]);
        if (reason == ExclusionReason::kNotNominal) continue;  // not assessed
        const CellIndex cell{s->first.row + i / s->size, s->first.col + i % s->size};
        if (!geometry.contains(cell)) continue;
        Eigen::Vector3f colour;
        if (i == s->chosen) {
          colour = kChosenColour;
        } else if (reason != ExclusionReason::kNone) {
          colour = kExcludedColour;
        } else if (std::isfinite(s->q[is])) {
          colour = ramp(viridis(), qmax > qmin ? (s->q[is] - qmin) / (qmax - qmin) : 0.0);
        } else {
          colour = kUnscoredColour;
        }
        const Eigen::Vector2d xy = cellCentre(geometry, cell);
        const auto z = static_cast<float>(heights(cell)) + kOverlayLift * (i == s->chosen ? 2 : 1);
        const Eigen::Vector3f c(static_cast<float>(xy.x()), static_cast<float>(xy.y()), z);
        addQuad(v, idx, c + Eigen::Vector3f(-half, -half, 0), c + Eigen::Vector3f(half, -half, 0),
                c + Eigen::Vector3f(half, half, 0), c + Eigen::Vector3f(-half, half, 0), up,
                colour);
      }
    }
  }
  if (layers.trunk_path && recording.frames.size() > 1) {
    // A ribbon on the ground under the trunk's path so far.
    const std::size_t end = frameAtTime(recording, time);
    Eigen::Vector3f previous = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
    auto ground = [this](const Eigen::Vector3d& p) {
      return Eigen::Vector3f(static_cast<float>(p.x()), static_cast<float>(p.y()),
                             static_cast<float>(heightAt(p.head<2>())) + 1.5f * kOverlayLift);
    };
    for (std::size_t i = 0; i <= end; ++i) {
      const Eigen::Vector3f p = ground(recording.frames[i].bodies.trunk.translation());
      if (previous.allFinite()) {
        const Eigen::Vector3f d = p - previous;
        const Eigen::Vector2f dxy = d.head<2>();
        if (dxy.norm() < 1e-3f) continue;  // merge tiny steps (sway)
        const Eigen::Vector2f side2 =
            Eigen::Vector2f(-dxy.y(), dxy.x()).normalized() * kPathHalfWidth;
        const Eigen::Vector3f side(side2.x(), side2.y(), 0.0f);
        addQuad(v, idx, previous - side, p - side, p + side, previous + side, up, kPathColour);
      }
      previous = p;
    }
  }
  overlay.upload(v, idx, GL_DYNAMIC_DRAW);
}

SceneRenderer::SceneRenderer(const WalkRecording& recording) : gpu_(std::make_unique<GpuScene>()) {
  GpuScene& g = *gpu_;
  const GLuint vs = compileShader(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compileShader(GL_FRAGMENT_SHADER, kFragmentShader);
  g.program = glCreateProgram();
  glAttachShader(g.program, vs);
  glAttachShader(g.program, fs);
  glLinkProgram(g.program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(g.program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("viewer: shader program does not link");
  g.u_view_proj = glGetUniformLocation(g.program, "u_view_proj");
  g.u_model = glGetUniformLocation(g.program, "u_model");
  g.u_normal_matrix = glGetUniformLocation(g.program, "u_normal_matrix");
  g.u_colour = glGetUniformLocation(g.program, "u_colour");
  g.u_vertex_colour = glGetUniformLocation(g.program, "u_vertex_colour");
  g.u_light_dir = glGetUniformLocation(g.program, "u_light_dir");
  g.u_ambient = glGetUniformLocation(g.program, "u_ambient");
  g.u_checker = glGetUniformLocation(g.program, "u_checker");
  buildBox(g.box);
  buildSphere(g.sphere, 16, 10);
  buildRound(g.cylinder, 12, false);
  buildRound(g.cone, 12, true);
  g.buildTerrain(recording);
}

SceneRenderer::~SceneRenderer() {
  GpuScene& g = *gpu_;
  for (Mesh* m : {&g.terrain, &g.box, &g.sphere, &g.cylinder, &g.cone, &g.overlay})
    m->release();
  if (g.program != 0) glDeleteProgram(g.program);
}

bool SceneRenderer::hasLayer(ColourLayer layer) const noexcept {
  return gpu_->has_layer[static_cast<std::size_t>(layer)];
}

void SceneRenderer::draw(const WalkRecording& recording, double time, const OrbitCamera& camera,
                         const SceneLayers& layers, int width_px, int height_px) {
  GpuScene& g = *gpu_;
  glViewport(0, 0, width_px, height_px);
  glClearColor(kClearColour.x(), kClearColour.y(), kClearColour.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glUseProgram(g.program);
  const Eigen::Matrix4f view_proj =
      camera.viewProjection(static_cast<double>(width_px) / std::max(height_px, 1));
  glUniformMatrix4fv(g.u_view_proj, 1, GL_FALSE, view_proj.data());
  const Eigen::Vector3f light = Eigen::Vector3f(0.35f, 0.25f, 0.90f).normalized();
  glUniform3f(g.u_light_dir, light.x(), light.y(), light.z());

  // Terrain, in the chosen layer's colours.
  const ColourLayer colour = hasLayer(layers.colour) ? layers.colour : ColourLayer::kHeight;
  if (colour != g.uploaded) g.uploadColours(colour);
  glUniform1i(g.u_vertex_colour, 1);
  glUniform1f(g.u_ambient, 0.35f);
  glUniform1f(g.u_checker, colour == ColourLayer::kHeight ? kCheckerSize : 0.0f);
  g.setPlacement(Placement{});
  g.drawTerrain(camera, view_proj, height_px);
  glUniform1f(g.u_checker, 0.0f);

  if (recording.frames.empty()) return;
  const RecordedFrame frame = interpolateFrame(recording, time);

  // Q windows and the path: flat overlays, lit from above.
  g.buildOverlay(recording, time, layers);
  glUniform1f(g.u_ambient, 0.8f);
  g.setPlacement(Placement{});
  g.overlay.draw();

  // Bodies: a high ambient term keeps their colours recognisable in shadow.
  glUniform1i(g.u_vertex_colour, 0);
  glUniform1f(g.u_ambient, 0.55f);
  const BodyShapes& shapes = recording.shapes;
  if (layers.robot) {
    g.drawMesh(
        g.box,
        place(frame.bodies.trunk.linear(), frame.bodies.trunk.translation(), shapes.trunk_size),
        kTrunkColour);
    for (std::size_t l = 0; l < kLegCount; ++l) {
      for (std::size_t j = 0; j < 3; ++j) {
        g.drawCapsule(frame.bodies.links[l][j], shapes.link_length[l][j], shapes.link_radius,
                      kLegColour);
      }
      g.drawMesh(g.sphere,
                 place(Eigen::Matrix3d::Identity(), frame.bodies.feet[l],
                       Eigen::Vector3d::Constant(shapes.foot_radius)),
                 kFootColour);
    }
  }
  if (layers.contacts) {
    for (std::size_t l = 0; l < kLegCount; ++l) {
      if (!frame.contact[l] || !frame.contact_point[l].allFinite()) continue;
      g.drawMesh(g.sphere,
                 place(Eigen::Matrix3d::Identity(), frame.contact_point[l],
                       Eigen::Vector3d::Constant(kContactRadius)),
                 kContactColour);
    }
  }
  if (layers.slip_arrows) {
    for (const RecordedStance& s : recording.stances) {
      if (s.end_time > time || !s.first_contact.allFinite() || !s.last_contact.allFinite())
        continue;
      const Eigen::Vector3d d = (s.last_contact - s.first_contact) * layers.slip_arrow_scale;
      const double length = d.norm();
      if (length < 1e-5) continue;
      const Eigen::Matrix3d r = frameAlong(d);
      const Eigen::Vector3d start = s.first_contact + Eigen::Vector3d(0.0, 0.0, kOverlayLift);
      const double head = std::min(0.35 * length, 0.012);
      const double shaft = length - head;
      g.drawMesh(
          g.cylinder,
          place(r, start + r.col(0) * (0.5 * shaft), {shaft, kArrowShaftRadius, kArrowShaftRadius}),
          kSlipColour);
      g.drawMesh(g.cone,
                 place(r, start + r.col(0) * shaft, {head, kArrowHeadRadius, kArrowHeadRadius}),
                 kSlipColour);
    }
  }
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace foothold
