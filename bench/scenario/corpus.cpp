#include "bench/scenario/corpus.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <system_error>

#include "bench/io/atomic_write.hpp"
#include "bench/io/sha256.hpp"
#include "bench/scenario/scenario_loader.hpp"

namespace smoothbench {

std::vector<CorpusFile> collectCorpusFiles(const std::vector<std::filesystem::path>& arguments,
                                           std::vector<std::string>& bad_files) {
  namespace fs = std::filesystem;
  std::vector<CorpusFile> files;
  for (const auto& argument : arguments) {
    std::error_code error;
    if (fs::is_directory(argument, error)) {
      fs::recursive_directory_iterator it(argument, error), end;
      if (error) {
        bad_files.push_back(argument.string() + ": cannot list directory: " + error.message());
        continue;
      }
      for (; it != end; it.increment(error)) {
        if (error) {
          bad_files.push_back(argument.string() + ": cannot list directory: " + error.message());
          break;
        }
        const fs::path& entry = it->path();
        if (entry.filename().string().rfind('.', 0) == 0) {
          if (it->is_directory()) it.disable_recursion_pending();
          continue;
        }
        if (!it->is_regular_file() || entry.extension() != ".json") continue;
        files.push_back({entry, entry.lexically_relative(argument).generic_string()});
      }
    } else if (fs::exists(argument, error)) {
      files.push_back({argument, argument.filename().generic_string()});
    } else {
      bad_files.push_back(argument.string() + ": no such file or directory");
    }
  }
  std::sort(files.begin(), files.end(), [](const CorpusFile& a, const CorpusFile& b) {
    if (a.relative_name != b.relative_name) return a.relative_name < b.relative_name;
    return a.file < b.file;
  });
  return files;
}

std::string corpusVersion(std::vector<std::pair<std::string, std::string>> named_contents) {
  std::sort(named_contents.begin(), named_contents.end());
  Sha256 hash;
  for (const auto& [name, content] : named_contents) {
    hash.update(name);
    hash.update(std::string_view("\0", 1));
    hash.update(std::to_string(content.size()));
    hash.update(std::string_view("\0", 1));
    hash.update(content);
  }
  return "sha256:" + hash.hexDigest().substr(0, 16);
}

Corpus loadCorpus(const std::vector<std::filesystem::path>& arguments) {
  Corpus corpus;
  const auto files = collectCorpusFiles(arguments, corpus.bad_files);
  std::vector<std::pair<std::string, std::string>> loaded_contents;
  std::vector<std::pair<std::string, std::string>> name_and_file;
  std::set<std::string> names;
  for (const auto& file : files) {
    auto content = readWholeFile(file.file);
    if (!content) {
      corpus.bad_files.push_back(content.error());
      continue;
    }
    auto problem = parseScenario(*content, file.file.string());
    if (!problem) {
      // The loader's messages already start with the file name.
      corpus.bad_files.push_back(problem.error());
      continue;
    }
    name_and_file.emplace_back(problem->name, file.file.string());
    if (!names.insert(problem->name).second) continue;  // a duplicate: duplicate_names says so
    if (problem->source.empty()) problem->source = file.file.string();
    loaded_contents.emplace_back(file.relative_name, std::move(*content));
    corpus.scenarios.push_back(std::move(*problem));
  }
  std::sort(corpus.scenarios.begin(), corpus.scenarios.end(),
            [](const Problem& a, const Problem& b) { return a.name < b.name; });
  corpus.version = corpusVersion(std::move(loaded_contents));
  corpus.duplicate_names = duplicateNameMessages(name_and_file);
  return corpus;
}

std::vector<std::string> duplicateNameMessages(
    const std::vector<std::pair<std::string, std::string>>& name_and_file) {
  std::map<std::string, std::vector<std::string>> files_by_name;
  for (const auto& [name, file] : name_and_file) files_by_name[name].push_back(file);
  std::vector<std::string> messages;
  for (const auto& [name, files] : files_by_name) {
    if (files.size() < 2) continue;
    messages.push_back(fmt::format(
        "scenario name '{}' is held by {} files: {} (field 'name' must be unique in a corpus: "
        "results are keyed by it)",
        name, files.size(), fmt::join(files, ", ")));
  }
  return messages;
}

}  // namespace smoothbench
