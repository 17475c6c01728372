#include "foothold/core/text_file.hpp"

#include <fstream>
#include <sstream>

#include "foothold/core/error.hpp"

namespace foothold {

std::string readTextFile(const std::filesystem::path& path, std::string_view what) {
  // A directory opens as a stream on Linux and reads as nothing: refuse it.
  std::error_code ec;
  std::ifstream in;
  if (!std::filesystem::is_directory(path, ec)) in.open(path, std::ios::binary);
  if (!in.is_open())
    throw InputError("cannot read " + std::string(what) + " '" + path.string() + "'");
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw InputError(std::string(what) + " '" + path.string() + "': read error");
  return content.str();
}

}  // namespace foothold
