// Reading a whole input file into memory.
//
// The counterpart of atomic_file.hpp for input: configuration and data
// loaders read their file through readTextFile, so that a missing,
// unreadable or failing file is one clear InputError that names what the
// file was meant to be, never an empty string parsed as a valid document.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace foothold {

/// The bytes of `path`. Throws InputError "cannot read WHAT 'PATH'" when the
/// file cannot be opened and "WHAT 'PATH': read error" when reading fails.
[[nodiscard]] std::string readTextFile(const std::filesystem::path& path, std::string_view what);

}  // namespace foothold
