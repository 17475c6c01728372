// Where foothold finds the files it ships (the learned model, the figure
// script, the configs): in the source tree it was built from while that
// exists, else under the installed prefix (share/foothold, docs/installing.md).
// Environment variables that name a file explicitly are read by the callers.
#pragma once

#include <filesystem>
#include <string_view>

namespace foothold {

/// The shipped file at `relative` (e.g. "models/learned.json"): the source
/// tree's copy if it is there, else the installed one (which may not exist
/// either; the caller reports that).
std::filesystem::path shippedFile(std::string_view relative);

}  // namespace foothold
