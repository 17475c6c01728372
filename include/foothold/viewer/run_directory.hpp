// A `foothold walk` run directory as the viewer reads it: the recording
// (recording.bin.gz, docs/recording.md) and the summary figures of
// summary.json for the panel. Missing or corrupt files are InputErrors that
// name the file, so `view` and `render` exit 2 with a clear message.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "foothold/recording/walk_recording.hpp"

namespace foothold {

struct RunDirectory {
  std::filesystem::path dir;
  WalkRecording recording;
  /// Summary figures as (name, formatted value), in summary.json's order.
  std::vector<std::pair<std::string, std::string>> summary;
};

/// Reads DIR/recording.bin.gz and DIR/summary.json.
[[nodiscard]] RunDirectory loadRunDirectory(const std::filesystem::path& dir);

}  // namespace foothold
