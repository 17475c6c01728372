// What every fuzz harness checks: a reader given any bytes either returns or
// throws foothold::InputError (the command line's exit 2). Any other
// exception escapes the harness, and libFuzzer reports it as a crash, as it
// does a sanitizer finding, a hang or an out-of-memory.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "foothold/core/error.hpp"

namespace foothold::fuzz {

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs `read` and accepts only a return or an InputError.
template <typename Read>
void expectReturnOrInputError(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
    // The documented answer to bad input.
  }
}

/// A file of this process under the temporary directory, rewritten per input
/// (readers that take a path: the map loaders read the extension and the
/// sidecar beside it).
inline std::filesystem::path scratchFile(const std::string& name) {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("foothold-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir / name;
}

inline void writeFile(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline void removeFile(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
}

}  // namespace foothold::fuzz
