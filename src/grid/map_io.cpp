#include "foothold/grid/map_io.hpp"

#include <png.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/text_file.hpp"
#include "foothold/core/yaml_reader.hpp"

namespace foothold {
namespace {

constexpr double kDefaultResolution = 0.005;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw InputError("map file '" + path.string() + "': " + what);
}

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// What a sidecar may say; fields absent from the file stay empty.
struct Sidecar {
  std::optional<double> resolution;
  std::optional<Eigen::Vector2d> origin;
  std::optional<double> min_height;
  std::optional<double> max_height;
};

std::optional<Sidecar> readSidecar(const std::filesystem::path& map_path) {
  const std::filesystem::path path = sidecarPath(map_path);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  YamlSection root =
      YamlSection::parse(readTextFile(path, "sidecar"), "sidecar '" + path.string() + "'");
  Sidecar sidecar;
  sidecar.resolution = root.require<double>("resolution");
  root.read("origin", sidecar.origin);
  root.read("min_height", sidecar.min_height);
  root.read("max_height", sidecar.max_height);
  root.finish();
  if (*sidecar.resolution <= 0.0) {
    root.fail("resolution must be positive, got " + formatNumber(*sidecar.resolution));
  }
  return sidecar;
}

void writeSidecar(const std::filesystem::path& map_path, const GridGeometry& g,
                  std::optional<std::pair<double, double>> height_range) {
  std::string text;
  text += "# Geometry of " + map_path.filename().string() +
          ": cell (i, j) centre at origin + (j, i) * resolution, metres.\n";
  text += "resolution: " + formatNumber(g.resolution) + "\n";
  text += "origin: [" + formatNumber(g.origin.x()) + ", " + formatNumber(g.origin.y()) + "]\n";
  if (height_range) {
    text += "min_height: " + formatNumber(height_range->first) + "\n";
    text += "max_height: " + formatNumber(height_range->second) + "\n";
  }
  writeFileAtomically(sidecarPath(map_path), text);
}

GridGeometry resolveGeometry(int rows, int cols, const std::optional<Sidecar>& sidecar,
                             const MapLoadOptions& options) {
  GridGeometry g;
  g.rows = rows;
  g.cols = cols;
  g.resolution = options.resolution.value_or(sidecar && sidecar->resolution ? *sidecar->resolution
                                                                            : kDefaultResolution);
  g.origin = options.origin.value_or(sidecar && sidecar->origin ? *sidecar->origin
                                                                : Eigen::Vector2d::Zero());
  g.validate();
  return g;
}

// ---------------------------------------------------------------- CSV ----

HeightGrid loadCsv(const std::filesystem::path& path, const MapLoadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open for reading");
  std::vector<double> values;
  int cols = -1;
  int rows = 0;
  std::string line;
  int line_number = 0;
  int blank_run_start = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) {
      if (blank_run_start == 0) blank_run_start = line_number;
      continue;
    }
    if (blank_run_start != 0) {
      fail(path, "blank line " + std::to_string(blank_run_start) + " inside the data");
    }
    int count = 0;
    std::size_t pos = 0;
    while (true) {
      const std::size_t comma = line.find(',', pos);
      const std::size_t end = comma == std::string::npos ? line.size() : comma;
      std::size_t a = pos, b = end;
      while (a < b && (line[a] == ' ' || line[a] == '\t'))
        ++a;
      while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t'))
        --b;
      double value = 0.0;
      const std::string_view field(line.data() + a, b - a);
      const auto result = std::from_chars(field.data(), field.data() + field.size(), value);
      if (field.empty() || result.ec != std::errc() || result.ptr != field.data() + field.size() ||
          std::isinf(value)) {
        fail(path, "line " + std::to_string(line_number) + ", value " + std::to_string(count + 1) +
                       ": '" + std::string(field) +
                       "' is not a height in metres (use a number or nan)");
      }
      values.push_back(value);
      ++count;
      if (comma == std::string::npos) break;
      pos = comma + 1;
    }
    if (cols < 0) {
      cols = count;
    } else if (count != cols) {
      fail(path, "line " + std::to_string(line_number) + " has " + std::to_string(count) +
                     " values, line 1 has " + std::to_string(cols) + " (ragged rows)");
    }
    ++rows;
    if (static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) > kMaxGridCells) {
      fail(path, "more than " + std::to_string(kMaxGridCells) + " cells");
    }
  }
  if (rows == 0) fail(path, "empty file (no rows)");
  const GridGeometry g = resolveGeometry(rows, cols, readSidecar(path), options);
  HeightGrid grid(g);
  std::copy(values.begin(), values.end(), grid.values().begin());
  return grid;
}

void saveCsv(const HeightGrid& grid, const std::filesystem::path& path) {
  writeFileAtomically(path, [&grid](std::ostream& out) {
    std::string line;
    for (int i = 0; i < grid.rows(); ++i) {
      line.clear();
      for (int j = 0; j < grid.cols(); ++j) {
        if (j > 0) line += ',';
        line += formatNumber(grid(i, j));
      }
      line += '\n';
      out << line;
    }
  });
  writeSidecar(path, grid.geometry(), std::nullopt);
}

// ---------------------------------------------------------------- PNG ----

struct PngReadState {
  std::string error;
};

void pngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngReadState*>(png_get_error_ptr(png));
  if (state) state->error = message;
  png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};

struct PngImage {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  std::vector<std::uint16_t> pixels;
  std::vector<png_bytep> row_pointers;
  std::string problem;  ///< empty on success
  PngReadState state;
};

// Reads a 16-bit grayscale image after its 8 signature bytes. This frame
// calls setjmp, so it writes only through `image` (whose storage is the
// caller's), never to its own locals, which a longjmp could clobber.
void readPngPixels(std::FILE* file, PngImage& image) {
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &image.state, pngError, pngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    image.problem = "libpng could not start";
    return;
  }
  if (setjmp(png_jmpbuf(png)) == 0) {
    png_init_io(png, file);
    png_set_sig_bytes(png, 8);
    png_set_user_limits(png, 1u << 20, 1u << 20);
    png_read_info(png, info);
    image.width = png_get_image_width(png, info);
    image.height = png_get_image_height(png, info);
    const int bit_depth = png_get_bit_depth(png, info);
    const int color_type = png_get_color_type(png, info);
    if (color_type != PNG_COLOR_TYPE_GRAY || bit_depth != 16) {
      image.problem = "expected 16-bit grayscale, got bit depth " + std::to_string(bit_depth) +
                      (color_type == PNG_COLOR_TYPE_GRAY ? " grayscale" : " colour");
    } else if (static_cast<std::size_t>(image.width) * image.height > kMaxGridCells) {
      image.problem = "image of " + std::to_string(image.width) + " x " +
                      std::to_string(image.height) + " exceeds the limit of " +
                      std::to_string(kMaxGridCells) + " cells";
    } else {
      png_set_swap(png);  // PNG stores 16-bit samples big-endian.
      image.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
      image.row_pointers.resize(image.height);
      for (png_uint_32 r = 0; r < image.height; ++r) {
        image.row_pointers[r] =
            reinterpret_cast<png_bytep>(image.pixels.data() + std::size_t{r} * image.width);
      }
      png_read_image(png, image.row_pointers.data());
      png_read_end(png, nullptr);
    }
  } else {
    image.problem = "corrupt or truncated PNG (" + image.state.error + ")";
  }
  png_destroy_read_struct(&png, &info, nullptr);
}

HeightGrid loadPng(const std::filesystem::path& path, const MapLoadOptions& options) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.string().c_str(), "rb"));
  if (!file) fail(path, "cannot open for reading");
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    fail(path, "not a PNG file");
  }
  // IHDR is always the first chunk: check the claimed size before libpng
  // allocates anything for it.
  unsigned char ihdr[16] = {};
  if (std::fread(ihdr, 1, 16, file.get()) != 16 || std::memcmp(ihdr + 4, "IHDR", 4) != 0) {
    fail(path, "corrupt or truncated PNG (no image header)");
  }
  auto be32 = [](const unsigned char* b) {
    return (std::uint32_t{b[0]} << 24) | (std::uint32_t{b[1]} << 16) | (std::uint32_t{b[2]} << 8) |
           std::uint32_t{b[3]};
  };
  const std::size_t claimed_cells = std::size_t{be32(ihdr + 8)} * be32(ihdr + 12);
  if (claimed_cells > kMaxGridCells) {
    fail(path, "image of " + std::to_string(be32(ihdr + 8)) + " x " +
                   std::to_string(be32(ihdr + 12)) + " pixels exceeds the limit of " +
                   std::to_string(kMaxGridCells) + " cells");
  }
  std::fseek(file.get(), 8, SEEK_SET);
  const std::optional<Sidecar> sidecar = readSidecar(path);
  if (!sidecar || !sidecar->min_height || !sidecar->max_height) {
    fail(path, "a PNG map needs a sidecar '" + sidecarPath(path).string() +
                   "' with resolution, origin, min_height and max_height");
  }
  if (*sidecar->max_height < *sidecar->min_height) {
    fail(path, "sidecar max_height is below min_height");
  }

  PngImage image;
  readPngPixels(file.get(), image);
  if (!image.problem.empty()) fail(path, image.problem);
  const png_uint_32 width = image.width, height = image.height;
  const std::vector<std::uint16_t>& pixels = image.pixels;

  const GridGeometry g =
      resolveGeometry(static_cast<int>(height), static_cast<int>(width), sidecar, options);
  HeightGrid grid(g);
  const double lo = *sidecar->min_height;
  const double span = *sidecar->max_height - lo;
  auto out = grid.values();
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    out[k] = pixels[k] == 0 ? std::numeric_limits<double>::quiet_NaN()
                            : lo + span * (pixels[k] - 1) / 65534.0;
  }
  return grid;
}

void savePng(const HeightGrid& grid, const std::filesystem::path& path) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (double z : grid.values()) {
    if (std::isfinite(z)) {
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  }
  if (!std::isfinite(lo)) lo = hi = 0.0;
  const double span = hi - lo;
  std::vector<std::uint16_t> pixels(grid.values().size());
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    const double z = grid.values()[k];
    if (std::isnan(z)) {
      pixels[k] = 0;
    } else {
      const double t = span > 0.0 ? (z - lo) / span : 0.0;
      pixels[k] = static_cast<std::uint16_t>(1 + std::lround(t * 65534.0));
    }
  }
  writeFileAtomically(path, [&](std::ostream& out) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
      png_destroy_write_struct(&png, &info);
      throw InputError("libpng could not start writing '" + path.string() + "'");
    }
    if (setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      throw InputError("libpng failed writing '" + path.string() + "'");
    }
    png_set_write_fn(
        png, &out,
        [](png_structp p, png_bytep data, png_size_t length) {
          static_cast<std::ostream*>(png_get_io_ptr(p))
              ->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(length));
        },
        [](png_structp p) { static_cast<std::ostream*>(png_get_io_ptr(p))->flush(); });
    png_set_IHDR(png, info, static_cast<png_uint_32>(grid.cols()),
                 static_cast<png_uint_32>(grid.rows()), 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_set_swap(png);
    for (int r = 0; r < grid.rows(); ++r) {
      png_write_row(png, reinterpret_cast<png_bytep>(pixels.data() +
                                                     static_cast<std::size_t>(r) * grid.cols()));
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
  });
  writeSidecar(path, grid.geometry(), std::make_pair(lo, hi));
}

}  // namespace

std::filesystem::path sidecarPath(const std::filesystem::path& map_path) {
  std::filesystem::path p = map_path;
  p.replace_extension(".yaml");
  return p;
}

HeightGrid loadHeightGrid(const std::filesystem::path& path, const MapLoadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, "no such file");
  const std::string ext = lowerExtension(path);
  if (ext == ".csv") return loadCsv(path, options);
  if (ext == ".png") return loadPng(path, options);
  fail(path, "unknown extension '" + ext + "' (expected .csv or .png)");
}

void saveHeightGrid(const HeightGrid& grid, const std::filesystem::path& path) {
  if (grid.empty()) throw InputError("cannot save an empty grid to '" + path.string() + "'");
  const std::string ext = lowerExtension(path);
  if (ext == ".csv") return saveCsv(grid, path);
  if (ext == ".png") return savePng(grid, path);
  throw InputError("cannot save '" + path.string() + "': unknown extension '" + ext +
                   "' (expected .csv or .png)");
}

}  // namespace foothold
