#include "foothold/core/directories.hpp"

#include <string>
#include <system_error>

#include "foothold/core/error.hpp"

namespace foothold {

void createDirectories(const std::filesystem::path& dir, std::string_view option) {
  const std::string what = (option.empty() ? std::string() : std::string(option) + ": ") +
                           "cannot create directory '" + dir.string() + "': ";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw InputError(what + ec.message());
  }
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError(what + "a file of that name is there");
  }
}

}  // namespace foothold
