// Atomic result files.
//
// Every result foothold writes goes through writeFileAtomically: the content
// is written to a temporary file in the target's directory and renamed over
// the target only when complete, so a run that fails or is killed never
// leaves a half-written file that looks whole.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace foothold {

/// Writes `content` to `path` atomically (temporary file, flush, rename).
/// Throws InputError when the directory does not exist or is not writable.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

/// Streams into a temporary file through `write`, then renames it to `path`.
/// If `write` throws, the temporary file is removed and `path` is untouched.
void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);

}  // namespace foothold
