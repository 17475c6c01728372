#include "foothold/harness/sample_files.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/error.hpp"
#include "foothold/harness/json_integers.hpp"

namespace foothold {
namespace {

constexpr int kMaxShards = 100000;
constexpr const char* kSidecarFormat = "foothold-samples";
constexpr int kSidecarVersion = 1;

std::optional<long long> parseInteger(std::string_view text) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::vector<std::string> splitFields(std::string_view line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.emplace_back(
        line.substr(start, comma == std::string_view::npos ? line.npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

// The first key whose values differ between two protocol descriptions, for messages.
std::string firstDifference(const nlohmann::json& a, const nlohmann::json& b) {
  for (auto it = a.begin(); it != a.end(); ++it) {
    if (!b.contains(it.key())) return it.key() + " (missing in one)";
    if (b[it.key()] != it.value()) {
      return it.key() + " (" + it.value().dump() + " vs " + b[it.key()].dump() + ")";
    }
  }
  for (auto it = b.begin(); it != b.end(); ++it) {
    if (!a.contains(it.key())) return it.key() + " (missing in one)";
  }
  return "?";
}

struct SampleText {
  std::string header;
  std::vector<std::string> rows;
};

SampleText readSampleText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read the sample file");
  SampleText t;
  std::string line;
  if (!std::getline(in, t.header) || t.header.empty()) {
    throw InputError(path.string() + ": no header line");
  }
  while (std::getline(in, line)) {
    if (!line.empty()) t.rows.push_back(std::move(line));
  }
  return t;
}

}  // namespace

bool ShardSet::contains(std::size_t trial) const noexcept {
  const int k = static_cast<int>(trial % static_cast<std::size_t>(count)) + 1;
  return std::binary_search(indices.begin(), indices.end(), k);
}

std::string ShardSet::text() const {
  std::string s;
  for (int k : indices) {
    if (!s.empty()) s.push_back(',');
    s.append(std::to_string(k));
  }
  s.push_back('/');
  s.append(std::to_string(count));
  return s;
}

ShardSet parseShard(std::string_view text) {
  const std::size_t slash = text.find('/');
  const auto bad = [&]() {
    return InputError("shard: '" + std::string(text) +
                      "' is not k/n with 1 <= k <= n <= 100000 (e.g. 3/10)");
  };
  if (slash == std::string_view::npos) throw bad();
  const auto k = parseInteger(text.substr(0, slash));
  const auto n = parseInteger(text.substr(slash + 1));
  if (!k || !n || *n < 1 || *n > kMaxShards || *k < 1 || *k > *n) throw bad();
  ShardSet s;
  s.count = static_cast<int>(*n);
  s.indices = {static_cast<int>(*k)};
  return s;
}

std::filesystem::path sampleSidecarPath(const std::filesystem::path& samples) {
  std::filesystem::path p = samples;
  p += ".json";
  return p;
}

void writeSampleFile(const std::filesystem::path& path, const std::string& header,
                     std::span<const std::string> rows, const SampleFileInfo& info) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << header << '\n';
    for (const std::string& row : rows)
      out << row << '\n';
  });
  nlohmann::json j;
  j["format"] = kSidecarFormat;
  j["format_version"] = kSidecarVersion;
  j["protocol"] = nlohmann::json::parse(info.protocol);
  j["shard"] = {{"count", info.shards.count}, {"indices", info.shards.indices}};
  j["trials"] = info.trials;
  j["samples"] = info.samples;
  j["dropped_stances"] = info.dropped;
  j["failed_trials"] = info.failed_trials;
  writeFileAtomically(sampleSidecarPath(path), j.dump(2) + "\n");
}

SampleFileInfo readSampleSidecar(const std::filesystem::path& samples) {
  const std::filesystem::path path = sampleSidecarPath(samples);
  std::ifstream in(path);
  if (!in) {
    throw InputError(path.string() + ": missing sidecar of " + samples.string() +
                     " (written by `foothold collect` beside its output)");
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    const nlohmann::json j = nlohmann::json::parse(text.str());
    if (j.at("format").get<std::string>() != kSidecarFormat) {
      throw InputError(path.string() + ": not a foothold sample sidecar");
    }
    if (jsonIntegerAt<int>(j, "format_version") > kSidecarVersion) {
      throw InputError(path.string() + ": format_version is newer than this foothold reads");
    }
    SampleFileInfo info;
    info.protocol = j.at("protocol").dump();
    info.shards.count = jsonIntegerAt<int>(j.at("shard"), "count");
    info.shards.indices = jsonIntegersAt<int>(j.at("shard"), "indices");
    info.trials = jsonIntegerAt<std::size_t>(j, "trials");
    info.samples = jsonIntegerAt<std::size_t>(j, "samples");
    info.dropped = jsonIntegerAt<std::size_t>(j, "dropped_stances");
    info.failed_trials = jsonIntegersAt<std::size_t>(j, "failed_trials");
    const ShardSet& s = info.shards;
    if (s.count < 1 || s.indices.empty() || !std::is_sorted(s.indices.begin(), s.indices.end()) ||
        s.indices.front() < 1 || s.indices.back() > s.count ||
        std::adjacent_find(s.indices.begin(), s.indices.end()) != s.indices.end()) {
      throw InputError(path.string() + ": malformed shard entry");
    }
    return info;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": malformed sidecar: " + e.what());
  } catch (const JsonFieldError& e) {
    throw InputError(path.string() + ": malformed sidecar: " + e.what());
  }
}

SampleFileInfo mergeSampleFiles(std::span<const std::filesystem::path> parts,
                                const std::filesystem::path& out) {
  if (parts.empty()) throw InputError("merge: no sample file to merge");
  std::vector<SampleFileInfo> infos;
  std::vector<SampleText> texts;
  for (const std::filesystem::path& part : parts) {
    infos.push_back(readSampleSidecar(part));
    texts.push_back(readSampleText(part));
    if (texts.back().rows.size() != infos.back().samples) {
      throw InputError("merge: " + part.string() + " holds " +
                       std::to_string(texts.back().rows.size()) + " records, its sidecar says " +
                       std::to_string(infos.back().samples));
    }
  }
  const nlohmann::json protocol = nlohmann::json::parse(infos.front().protocol);
  SampleFileInfo merged;
  merged.protocol = infos.front().protocol;
  merged.shards.count = infos.front().shards.count;
  merged.shards.indices.clear();
  std::set<int> seen;
  std::set<std::size_t> failed;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const SampleFileInfo& info = infos[p];
    const nlohmann::json other = nlohmann::json::parse(info.protocol);
    if (other != protocol) {
      throw InputError("merge: " + parts[p].string() + " is from another protocol than " +
                       parts[0].string() + ": " + firstDifference(protocol, other) + " differs");
    }
    if (info.shards.count != merged.shards.count) {
      throw InputError("merge: " + parts[p].string() + " is a part of " +
                       std::to_string(info.shards.count) + " shards, " + parts[0].string() +
                       " of " + std::to_string(merged.shards.count));
    }
    for (int k : info.shards.indices) {
      if (!seen.insert(k).second) {
        throw InputError("merge: shard " + std::to_string(k) + "/" +
                         std::to_string(merged.shards.count) + " is in more than one part (" +
                         parts[p].string() + ")");
      }
    }
    if (texts[p].header != texts[0].header) {
      throw InputError("merge: " + parts[p].string() + " has other columns than " +
                       parts[0].string());
    }
    merged.trials += info.trials;
    merged.samples += info.samples;
    merged.dropped += info.dropped;
    failed.insert(info.failed_trials.begin(), info.failed_trials.end());
  }
  merged.shards.indices.assign(seen.begin(), seen.end());
  merged.failed_trials.assign(failed.begin(), failed.end());
  if (merged.shards.complete()) merged.shards = ShardSet{};

  // Records in trial order; a trial's records stay in their order.
  const std::vector<std::string> columns = splitFields(texts[0].header);
  const auto trial_column = std::find(columns.begin(), columns.end(), "trial");
  if (trial_column == columns.end()) {
    throw InputError("merge: " + parts[0].string() + " has no trial column");
  }
  const auto column = static_cast<std::size_t>(trial_column - columns.begin());
  std::vector<std::pair<long long, const std::string*>> keyed;
  keyed.reserve(merged.samples);
  for (std::size_t p = 0; p < parts.size(); ++p) {
    for (std::size_t r = 0; r < texts[p].rows.size(); ++r) {
      const std::vector<std::string> fields = splitFields(texts[p].rows[r]);
      const auto trial =
          column < fields.size() ? parseInteger(fields[column]) : std::optional<long long>{};
      if (!trial) {
        throw InputError("merge: " + parts[p].string() + ":" + std::to_string(r + 2) +
                         ": no trial number");
      }
      keyed.emplace_back(*trial, &texts[p].rows[r]);
    }
  }
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> rows;
  rows.reserve(keyed.size());
  for (const auto& [trial, row] : keyed)
    rows.push_back(*row);
  writeSampleFile(out, texts[0].header, rows, merged);
  return merged;
}

}  // namespace foothold
