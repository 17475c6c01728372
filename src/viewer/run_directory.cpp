#include "foothold/viewer/run_directory.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "foothold/core/error.hpp"

namespace foothold {

RunDirectory loadRunDirectory(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw InputError("run directory '" + dir.string() + "' does not exist");
  }
  RunDirectory run;
  run.dir = dir;
  const std::filesystem::path recording = dir / kWalkRecordingFileName;
  if (!std::filesystem::exists(recording)) {
    throw InputError("run directory '" + dir.string() + "' has no " +
                     std::string(kWalkRecordingFileName) +
                     " (record it with `foothold walk --out`)");
  }
  run.recording = loadWalkRecording(recording);
  if (run.recording.frames.empty()) {
    throw InputError("recording '" + recording.string() + "' has no frames");
  }
  const std::filesystem::path summary = dir / "summary.json";
  std::ifstream in(summary);
  if (!in) throw InputError("run directory '" + dir.string() + "' has no summary.json");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("'" + summary.string() + "' is not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw InputError("'" + summary.string() + "' is not a JSON object");
  for (const auto& [key, value] : j.items()) {
    std::string text;
    if (value.is_number_float()) {
      text = fmt::format("{:.4g}", value.get<double>());
    } else if (value.is_string()) {
      text = value.get<std::string>();
    } else {
      text = value.dump();
    }
    run.summary.emplace_back(key, text);
  }
  return run;
}

}  // namespace foothold
