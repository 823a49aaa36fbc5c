// The journal of a bench run: every finished row appended, as it finishes, to
// <output directory>/run-journal.jsonl, so that a run that is interrupted (SIGINT, SIGTERM) or
// killed keeps what it did, and `run --resume` goes on from there.
//
// Format, one JSON object a line:
//   {"smoothbench_journal": 1, "corpus_version": "sha256:…", "options": "…"}   (first line)
//   {"phase": "quality", "row": {…}}   a row made by the quality pass
//   {"phase": "timing", "row": {…}}    the same row with its timing columns (or the status a worker
//                                      death while it was timed gave it)
// where a row is its results.json line (read back exactly). Each line is written with one write()
// to a file opened O_APPEND, so a killed run leaves whole lines plus at most one partial last line,
// which reading ignores. "options" is the text of everything that decides the rows (solvers,
// tables, shard, timing and isolation options; not --jobs, --out or the report): a resumed run
// must have the same corpus version and the same options text.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "bench/results/results.hpp"
#include "bench/run/run_options.hpp"
#include "solvers/expected.hpp"

namespace smoothbench {

inline constexpr std::string_view kJournalFileName = "run-journal.jsonl";

/// What a run must share with the journal it resumes.
struct JournalIdentity {
  std::string corpus_version;
  std::string options;
};

class RunJournal {
 public:
  /// A new journal at `file` (replacing any), its first line written. Error: the file cannot be
  /// created or written.
  static Expected<RunJournal> create(const std::filesystem::path& file,
                                     const JournalIdentity& identity);
  /// Reads the journal at `file` into `rows` and opens it for appending. Errors (a clear refusal
  /// to resume): no journal, a journal whose corpus version or options differ from `identity`
  /// (both values named), a damaged line other than the last.
  static Expected<RunJournal> resume(const std::filesystem::path& file,
                                     const JournalIdentity& identity, ResumedRows& rows);

  RunJournal(RunJournal&& other) noexcept;
  RunJournal& operator=(RunJournal&& other) noexcept;
  RunJournal(const RunJournal&) = delete;
  RunJournal& operator=(const RunJournal&) = delete;
  ~RunJournal();

  /// Appends one row of `phase` ("quality" or "timing"). False when the write failed.
  bool append(std::string_view phase, const ResultRow& row);

 private:
  explicit RunJournal(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace smoothbench
