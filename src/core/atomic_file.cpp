#include "foothold/core/atomic_file.hpp"

#include <atomic>
#include <fstream>
#include <random>
#include <string>
#include <system_error>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
  // A per-process counter plus a random tag keeps parallel writers in one
  // directory (several jobs, several processes) from sharing a temporary.
  static std::atomic<unsigned> counter{0};
  static const unsigned tag = std::random_device{}();
  std::filesystem::path tmp = path;
  tmp += ".tmp." + std::to_string(tag) + "." + std::to_string(counter.fetch_add(1));
  return tmp;
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path parent =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(parent, ec)) {
    throw InputError("cannot write '" + path.string() + "': directory '" + parent.string() +
                     "' does not exist");
  }
  const std::filesystem::path tmp = temporaryPathFor(path);
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot open '" + tmp.string() + "' for writing");
    write(out);
    out.flush();
    if (!out) throw InputError("writing '" + path.string() + "' failed (disk full?)");
    out.close();
    std::filesystem::rename(tmp, path);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  writeFileAtomically(path, [content](std::ostream& out) {
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
  });
}

}  // namespace foothold
