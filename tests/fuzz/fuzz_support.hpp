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
/// The directory goes when the fuzzer exits normally (libFuzzer has no
/// tear-down hook; a static's destructor runs at exit).
inline std::filesystem::path scratchFile(const std::string& name) {
  struct ScratchDirectory {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("foothold-fuzz-" + std::to_string(::getpid()));
    ScratchDirectory() { std::filesystem::create_directories(path); }
    ~ScratchDirectory() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const ScratchDirectory dir;
  return dir.path / name;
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
