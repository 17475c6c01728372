#include "foothold/harness/sample_journal.hpp"

#include <charconv>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

constexpr std::string_view kMagic = "#foothold-sample-journal 1";
constexpr std::string_view kProtocolPrefix = "#protocol ";
constexpr std::string_view kShardPrefix = "#shard ";
constexpr std::string_view kTrailerPrefix = "#trial ";

std::optional<std::size_t> parseCount(std::string_view text) {
  std::size_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return v;
}

// One line for the trailer: no line breaks inside an error message.
std::string oneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

void writeBlock(std::ostream& out, const TrialSamples& t) {
  for (const std::string& row : t.rows)
    out << row << '\n';
  out << kTrailerPrefix << t.trial << ' ' << t.rows.size() << ' ' << t.dropped << ' '
      << (t.error.empty() ? std::string("ok") : "error " + oneLine(t.error)) << '\n';
}

void writeHead(std::ostream& out, const JournalIdentity& id) {
  out << kMagic << '\n'
      << kProtocolPrefix << id.protocol << '\n'
      << kShardPrefix << id.shard.text() << '\n'
      << id.header << '\n';
}

// Parses "#trial t rows dropped ok|error message"; nullopt if malformed.
struct Trailer {
  std::size_t trial = 0, rows = 0, dropped = 0;
  std::string error;
};
std::optional<Trailer> parseTrailer(std::string_view line) {
  line.remove_prefix(kTrailerPrefix.size());
  Trailer t;
  std::size_t* targets[] = {&t.trial, &t.rows, &t.dropped};
  for (std::size_t* target : targets) {
    const std::size_t space = line.find(' ');
    if (space == std::string_view::npos) return std::nullopt;
    const auto value = parseCount(line.substr(0, space));
    if (!value) return std::nullopt;
    *target = *value;
    line.remove_prefix(space + 1);
  }
  if (line == "ok") return t;
  if (line.starts_with("error ")) {
    t.error = std::string(line.substr(6));
    if (t.rows != 0) return std::nullopt;
    return t;
  }
  return std::nullopt;
}

}  // namespace

std::filesystem::path sampleJournalPath(const std::filesystem::path& samples) {
  std::filesystem::path p = samples;
  p += ".journal";
  return p;
}

std::map<std::size_t, TrialSamples> readSampleJournal(const std::filesystem::path& path,
                                                      const JournalIdentity& identity) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read the journal");
  std::string line;
  const auto head = [&](std::string_view what) {
    if (!std::getline(in, line)) {
      throw InputError(path.string() + ": not a foothold sample journal (no " + std::string(what) +
                       " line)");
    }
    return std::string_view(line);
  };
  if (head("first") != kMagic) throw InputError(path.string() + ": not a foothold sample journal");
  if (std::string_view p = head("protocol");
      !p.starts_with(kProtocolPrefix) || p.substr(kProtocolPrefix.size()) != identity.protocol) {
    throw InputError(path.string() +
                     ": the journal is of another protocol (other strategy, seed, trials or "
                     "parameters); rerun with the same options, or delete it to start afresh");
  }
  if (std::string_view s = head("shard");
      !s.starts_with(kShardPrefix) || s.substr(kShardPrefix.size()) != identity.shard.text()) {
    throw InputError(path.string() + ": the journal is of another shard than " +
                     identity.shard.text());
  }
  if (head("header") != identity.header) {
    throw InputError(path.string() + ": the journal's columns differ from this build's");
  }

  std::map<std::size_t, TrialSamples> trials;
  std::vector<std::string> pending;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no line break: a torn write
    if (!line.starts_with('#')) {
      pending.push_back(std::move(line));
      continue;
    }
    const std::optional<Trailer> t =
        line.starts_with(kTrailerPrefix) ? parseTrailer(line) : std::nullopt;
    if (t && t->rows == pending.size()) {
      TrialSamples samples;
      samples.trial = t->trial;
      samples.rows = std::move(pending);
      samples.dropped = t->dropped;
      samples.error = t->error;
      trials[t->trial] = std::move(samples);
    }
    pending.clear();
  }
  return trials;
}

SampleJournalWriter::SampleJournalWriter(const std::filesystem::path& path,
                                         const JournalIdentity& identity,
                                         const std::map<std::size_t, TrialSamples>& existing)
    : path_(path) {
  writeFileAtomically(path, [&](std::ostream& out) {
    writeHead(out, identity);
    for (const auto& [trial, samples] : existing)
      writeBlock(out, samples);
  });
  out_.open(path, std::ios::binary | std::ios::app);
  if (!out_) throw InputError(path.string() + ": cannot open the journal for appending");
}

void SampleJournalWriter::append(const TrialSamples& trial) {
  std::ostringstream block;
  writeBlock(block, trial);
  const std::lock_guard lock(mutex_);
  out_ << block.str();
  out_.flush();
  if (!out_) throw InputError(path_.string() + ": writing the journal failed");
}

}  // namespace foothold
