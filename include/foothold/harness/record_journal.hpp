// The journal of a long run of independent items (benchmark walks,
// evaluation walks): what lets a stopped or killed run continue.
//
// The first line is the run's identity (one line of text, typically JSON:
// what the items depend on); every finished item is appended as one JSON
// line {"item": k, "record": {...}}, written whole and flushed, so that a
// run killed at any moment leaves at most one torn line at the end, which
// reading drops. A journal of another identity is refused rather than mixed
// in, and a bad line before the last is a corrupt journal, not a silent
// skip. The records are the caller's: keep every field, since a resumed run
// must write what one that ran through would have written.
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold {

/// The records of the journal at `path`, by item, each turned into a T by
/// `parse` (which throws nlohmann::json::exception or InputError on a record
/// it cannot read). InputError when the file cannot be read, its first line
/// is not `identity` (the message says `what` belongs to another plan), an
/// item is ≥ `items`, or a line before the last is not a record.
template <typename T>
[[nodiscard]] std::map<std::size_t, T> readRecordJournal(
    const std::filesystem::path& path, const std::string& identity, std::size_t items,
    const std::string& what, const std::function<T(const nlohmann::json&)>& parse);

/// The records a run keeps when it starts: none when `path` is empty or
/// holds no journal; when one is there, InputError unless `resume` (the
/// message names the interrupted `what` and says `how_to_continue`), else
/// readRecordJournal.
template <typename T>
[[nodiscard]] std::map<std::size_t, T> recordsToResume(
    const std::filesystem::path& path, bool resume, const std::string& identity, std::size_t items,
    const std::string& what, const std::string& how_to_continue,
    const std::function<T(const nlohmann::json&)>& parse);

/// Appends records to a journal; append() may be called from several threads.
class RecordJournalWriter {
 public:
  /// Writes a fresh journal holding `identity` and `existing` (atomically),
  /// then opens it for appending. InputError when it cannot.
  RecordJournalWriter(const std::filesystem::path& path, const std::string& identity,
                      const std::map<std::size_t, nlohmann::json>& existing);
  /// Writes one record's line and flushes it. InputError when the write fails.
  void append(std::size_t item, const nlohmann::json& record);

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::mutex mutex_;
};

namespace record_journal_detail {
/// The complete lines after the identity, checked; see readRecordJournal.
std::map<std::size_t, nlohmann::json> readRecords(const std::filesystem::path& path,
                                                  const std::string& identity, std::size_t items,
                                                  const std::string& what);
/// True when `path` names a journal that is there; InputError unless
/// `resume` when it is.
bool journalToResume(const std::filesystem::path& path, bool resume, const std::string& what,
                     const std::string& how_to_continue);
/// InputError: the record of `item` is not one of this run's.
[[noreturn]] void failCorrupt(const std::filesystem::path& path, std::size_t item);
}  // namespace record_journal_detail

template <typename T>
std::map<std::size_t, T> readRecordJournal(const std::filesystem::path& path,
                                           const std::string& identity, std::size_t items,
                                           const std::string& what,
                                           const std::function<T(const nlohmann::json&)>& parse) {
  std::map<std::size_t, T> records;
  for (auto& [item, record] : record_journal_detail::readRecords(path, identity, items, what)) {
    try {
      records.emplace(item, parse(record));
    } catch (const nlohmann::json::exception&) {
      record_journal_detail::failCorrupt(path, item);
    } catch (const InputError&) {
      record_journal_detail::failCorrupt(path, item);
    }
  }
  return records;
}

template <typename T>
std::map<std::size_t, T> recordsToResume(const std::filesystem::path& path, bool resume,
                                         const std::string& identity, std::size_t items,
                                         const std::string& what,
                                         const std::string& how_to_continue,
                                         const std::function<T(const nlohmann::json&)>& parse) {
  if (!record_journal_detail::journalToResume(path, resume, what, how_to_continue)) return {};
  return readRecordJournal<T>(path, identity, items, what, parse);
}

}  // namespace foothold
