#include "bench/run/run_journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "bench/io/json_output.hpp"
#include "bench/io/json_reader.hpp"
#include "bench/results/results_io.hpp"

namespace smoothbench {
namespace {

constexpr int kJournalFormat = 1;

bool writeLine(int fd, const std::string& line) {
  // One write() per line (O_APPEND): a killed run leaves whole lines and at most one partial one.
  std::string_view data = line;
  while (!data.empty()) {
    const ssize_t written = ::write(fd, data.data(), data.size());
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return false;
    data.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

std::string headerLine(const JournalIdentity& identity) {
  OutputJson header = OutputJson::object();
  header["smoothbench_journal"] = kJournalFormat;
  header["corpus_version"] = identity.corpus_version;
  header["options"] = identity.options;
  return dumpCompact(header) + "\n";
}

Expected<int> openForAppend(const std::filesystem::path& file, int extra_flags) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC | extra_flags, 0644);
  if (fd < 0) {
    return Error{fmt::format("journal {}: cannot open for writing: {}", file.string(),
                             std::strerror(errno))};
  }
  return fd;
}

// The identity recorded in a journal's first line.
Expected<JournalIdentity> readHeader(const std::string& line, const std::string& source) {
  auto document = parseJsonDocument(line, source);
  if (!document) return Error{document.error()};
  const JsonCursor header(*document, source);
  auto format = header.member("smoothbench_journal").integer();
  if (!format) return Error{"not a smoothbench run journal: " + format.error()};
  if (*format != kJournalFormat) {
    return Error{fmt::format("{}: journal format {} is not the format {} this build writes", source,
                             *format, kJournalFormat)};
  }
  JournalIdentity identity;
  auto corpus = header.member("corpus_version").string();
  if (!corpus) return Error{corpus.error()};
  auto options = header.member("options").string();
  if (!options) return Error{options.error()};
  identity.corpus_version = std::move(*corpus);
  identity.options = std::move(*options);
  return identity;
}

}  // namespace

Expected<RunJournal> RunJournal::create(const std::filesystem::path& file,
                                        const JournalIdentity& identity) {
  // The output directory is made here first: its failure is the one to name, not the journal's.
  std::error_code error;
  std::filesystem::create_directories(file.parent_path(), error);
  if (error) {
    return Error{fmt::format("the output directory {} cannot be created: {}",
                             file.parent_path().string(), error.message())};
  }
  auto fd = openForAppend(file, O_CREAT | O_TRUNC);
  if (!fd) return Error{fd.error()};
  RunJournal journal(*fd);
  if (!writeLine(*fd, headerLine(identity))) {
    return Error{fmt::format("journal {}: cannot write: {}", file.string(), std::strerror(errno))};
  }
  return journal;
}

Expected<RunJournal> RunJournal::resume(const std::filesystem::path& file,
                                        const JournalIdentity& identity, ResumedRows& rows) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    return Error{fmt::format(
        "nothing to resume: no journal {} (a run writes it as it goes and removes it once its "
        "results are written)",
        file.string())};
  }
  std::stringstream text;
  text << in.rdbuf();
  std::vector<std::string> lines;
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  // A final line without its newline was cut short by the kill: it is not a row.
  const std::string all = text.str();
  if (!all.empty() && all.back() != '\n' && !lines.empty()) lines.pop_back();
  if (lines.empty()) return Error{"journal " + file.string() + ": empty, nothing to resume"};
  auto recorded = readHeader(lines[0], file.string() + ":1");
  if (!recorded) return Error{"journal " + file.string() + ": " + recorded.error()};
  if (recorded->corpus_version != identity.corpus_version) {
    return Error{
        fmt::format("cannot resume: the journal {} is of corpus {}, this corpus is {} (run without "
                    "--resume to start afresh)",
                    file.string(), recorded->corpus_version, identity.corpus_version)};
  }
  if (recorded->options != identity.options) {
    return Error{fmt::format(
        "cannot resume: the journal {} was made with options \"{}\", these are \"{}\" (resume "
        "with the same options, or run without --resume to start afresh)",
        file.string(), recorded->options, identity.options)};
  }
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string source = fmt::format("journal {} line {}", file.string(), i + 1);
    auto document = parseJsonDocument(lines[i], source);
    if (!document) return Error{"cannot resume: " + document.error()};
    const JsonCursor entry(*document, source);
    auto phase = entry.member("phase").string();
    if (!phase) return Error{"cannot resume: " + phase.error()};
    auto row = resultRowFromJson(entry.member("row"));
    if (!row) return Error{"cannot resume: " + row.error()};
    if (*phase == "quality") {
      rows.quality.push_back(std::move(*row));
    } else if (*phase == "timing") {
      rows.timed.push_back(std::move(*row));
    } else {
      return Error{
          fmt::format("cannot resume: {}: phase '{}' is not quality or timing", source, *phase)};
    }
  }
  // Cut a partial last line off, so that appended lines start on a line of their own.
  std::error_code ignored;
  std::size_t whole = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) whole += lines[i].size() + 1;
  if (whole < all.size()) std::filesystem::resize_file(file, whole, ignored);
  auto fd = openForAppend(file, 0);
  if (!fd) return Error{fd.error()};
  return RunJournal(*fd);
}

RunJournal::RunJournal(RunJournal&& other) noexcept : fd_(other.fd_) {
  other.fd_ = -1;
}

RunJournal& RunJournal::operator=(RunJournal&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

RunJournal::~RunJournal() {
  if (fd_ >= 0) ::close(fd_);
}

bool RunJournal::append(std::string_view phase, const ResultRow& row) {
  return writeLine(
      fd_, fmt::format("{{\"phase\":\"{}\",\"row\":{}}}\n", phase, formatResultRowJson(row)));
}

}  // namespace smoothbench
