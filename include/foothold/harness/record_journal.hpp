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
#include <optional>
#include <string>
#include <utility>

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

/// `records` turned into T by `parse`; failCorrupt on one it cannot read.
template <typename T>
std::map<std::size_t, T> parseRecords(const std::filesystem::path& path,
                                      const std::map<std::size_t, nlohmann::json>& records,
                                      const std::function<T(const nlohmann::json&)>& parse) {
  std::map<std::size_t, T> parsed;
  for (const auto& [item, record] : records) {
    try {
      parsed.emplace(item, parse(record));
    } catch (const nlohmann::json::exception&) {
      failCorrupt(path, item);
    } catch (const InputError&) {
      failCorrupt(path, item);
    }
  }
  return parsed;
}
}  // namespace record_journal_detail

template <typename T>
std::map<std::size_t, T> readRecordJournal(const std::filesystem::path& path,
                                           const std::string& identity, std::size_t items,
                                           const std::string& what,
                                           const std::function<T(const nlohmann::json&)>& parse) {
  return record_journal_detail::parseRecords(
      path, record_journal_detail::readRecords(path, identity, items, what), parse);
}

/// Where a run keeps its journal and how it treats one left behind.
struct JournalPlan {
  std::filesystem::path path;   ///< empty: no journal
  bool resume = false;          ///< continue a journal that is there (else InputError)
  std::string identity;         ///< the first line: what the items depend on
  std::size_t items = 0;        ///< item numbers are below this
  std::string what;             ///< the run in words ("evaluation", "benchmark")
  std::string how_to_continue;  ///< for the message when a journal is there without `resume`
};

/// The journal of one run of items, opened when the run starts: the records
/// it keeps from a journal a stopped run left (refused unless plan.resume,
/// else read with readRecordJournal's rules), and a writer that starts the
/// journal afresh with exactly those lines, so that every item the run
/// finishes follows them. Without a path it keeps and writes nothing.
template <typename T>
class JournaledRun {
 public:
  JournaledRun(const JournalPlan& plan, const std::function<T(const nlohmann::json&)>& parse,
               std::function<nlohmann::json(const T&)> record)
      : record_(std::move(record)) {
    std::map<std::size_t, nlohmann::json> lines;
    if (record_journal_detail::journalToResume(plan.path, plan.resume, plan.what,
                                               plan.how_to_continue)) {
      lines = record_journal_detail::readRecords(plan.path, plan.identity, plan.items, plan.what);
      kept_ = record_journal_detail::parseRecords(plan.path, lines, parse);
    }
    if (!plan.path.empty()) writer_.emplace(plan.path, plan.identity, lines);
  }

  /// The items finished before, by item number.
  [[nodiscard]] const std::map<std::size_t, T>& kept() const noexcept { return kept_; }

  /// Journals one finished item (thread-safe); nothing without a journal.
  void append(std::size_t item, const T& value) {
    if (writer_) writer_->append(item, record_(value));
  }

 private:
  std::function<nlohmann::json(const T&)> record_;
  std::map<std::size_t, T> kept_;
  std::optional<RecordJournalWriter> writer_;
};

}  // namespace foothold
