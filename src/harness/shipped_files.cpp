#include "foothold/harness/shipped_files.hpp"

#include <system_error>

#ifndef FOOTHOLD_SOURCE_DIR
#define FOOTHOLD_SOURCE_DIR ""
#endif
#ifndef FOOTHOLD_INSTALL_DATA_DIR
#define FOOTHOLD_INSTALL_DATA_DIR ""
#endif

namespace foothold {

std::filesystem::path shippedFile(std::string_view relative) {
  const std::filesystem::path in_source = std::filesystem::path(FOOTHOLD_SOURCE_DIR) / relative;
  std::error_code ec;
  if (std::string_view(FOOTHOLD_SOURCE_DIR).empty() || !std::filesystem::exists(in_source, ec)) {
    return std::filesystem::path(FOOTHOLD_INSTALL_DATA_DIR) / relative;
  }
  return in_source;
}

}  // namespace foothold
