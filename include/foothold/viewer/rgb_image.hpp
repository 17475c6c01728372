// An 8-bit RGB image in memory and its PNG file: what `foothold render`
// and the viewer's --screenshot write, and what the tests read back.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace foothold {

/// Row-major RGB pixels, top row first.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width · height · 3 bytes
};

/// Writes `image` as an 8-bit RGB PNG, atomically. InputError if it is empty
/// or its buffer size does not match.
void savePng(const RgbImage& image, const std::filesystem::path& path);
/// Reads an 8-bit (or 16-bit, reduced) RGB/RGBA/grey PNG into RGB; InputError
/// naming the file when it is missing or not a PNG.
[[nodiscard]] RgbImage loadPng(const std::filesystem::path& path);

/// Flips rows in place (OpenGL reads the bottom row first).
void flipRows(RgbImage& image) noexcept;

}  // namespace foothold
