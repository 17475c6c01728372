// Output directories.
//
// Commands that write a result directory create it, with its parents, before
// the first file goes in; a directory that cannot be made is bad input (a
// path the user chose), reported with the path and the system's reason.
#pragma once

#include <filesystem>
#include <string_view>

namespace foothold {

/// Creates `dir` and its missing parents; nothing when it exists as a
/// directory. InputError naming the path (after `option`, e.g. "--out",
/// when given) when it cannot be made or is a file.
void createDirectories(const std::filesystem::path& dir, std::string_view option = {});

}  // namespace foothold
