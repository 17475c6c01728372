#include "foothold/harness/record_journal.hpp"

#include <sstream>
#include <vector>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/text_file.hpp"

namespace foothold {
namespace {

std::string recordLine(std::size_t item, const nlohmann::json& record) {
  return nlohmann::json{{"item", item}, {"record", record}}.dump() + "\n";
}

[[noreturn]] void failLine(const std::filesystem::path& path, std::size_t line) {
  throw InputError(path.string() + ": line " + std::to_string(line) +
                   " is not a record of this run; the journal is corrupt: delete it to start "
                   "afresh");
}

}  // namespace

namespace record_journal_detail {

std::map<std::size_t, nlohmann::json> readRecords(const std::filesystem::path& path,
                                                  const std::string& identity, std::size_t items,
                                                  const std::string& what) {
  const std::string text = readTextFile(path, "journal");
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != identity) {
    throw InputError(path.string() + ": the journal belongs to another " + what +
                     " (its plan or settings differ); delete it to start afresh");
  }
  std::vector<std::string> lines;
  while (std::getline(in, line))
    lines.push_back(line);
  // A complete line ends with a newline: a last one without is torn.
  const bool last_torn = !text.empty() && text.back() != '\n';
  std::map<std::size_t, nlohmann::json> records;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    if (n + 1 == lines.size() && last_torn) break;
    const nlohmann::json j = nlohmann::json::parse(lines[n], nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("item") || !j.contains("record") ||
        !j["item"].is_number_unsigned() || j["item"].get<std::size_t>() >= items) {
      failLine(path, n + 2);
    }
    records[j["item"].get<std::size_t>()] = j["record"];
  }
  return records;
}

bool journalToResume(const std::filesystem::path& path, bool resume, const std::string& what,
                     const std::string& how_to_continue) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::exists(path, ec)) return false;
  if (!resume) {
    throw InputError(path.string() + " exists: an interrupted " + what + "; " + how_to_continue +
                     ", or delete it to start afresh");
  }
  return true;
}

void failCorrupt(const std::filesystem::path& path, std::size_t item) {
  throw InputError(path.string() + ": the record of item " + std::to_string(item) +
                   " is not one of this run; the journal is corrupt: delete it to start afresh");
}

}  // namespace record_journal_detail

RecordJournalWriter::RecordJournalWriter(const std::filesystem::path& path,
                                         const std::string& identity,
                                         const std::map<std::size_t, nlohmann::json>& existing)
    : path_(path) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << identity << '\n';
    for (const auto& [item, record] : existing)
      out << recordLine(item, record);
  });
  out_.open(path, std::ios::app | std::ios::binary);
  if (!out_) throw InputError("cannot append to the journal " + path.string());
}

void RecordJournalWriter::append(std::size_t item, const nlohmann::json& record) {
  const std::string line = recordLine(item, record);
  const std::lock_guard lock(mutex_);
  out_ << line;
  out_.flush();
  if (!out_) throw InputError("cannot append to the journal " + path_.string());
}

}  // namespace foothold
