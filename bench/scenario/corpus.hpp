// The scenario corpus of a bench run: scenario files collected from --corpus arguments, loaded,
// and identified by a content hash (the corpus version every report records).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "solvers/problem.hpp"

namespace smoothbench {

struct CorpusFile {
  std::filesystem::path file;
  /// Name used in the corpus version: the path relative to the --corpus directory it was found
  /// under (generic '/' separators), or the file name for a file given directly.
  std::string relative_name;
};

struct Corpus {
  /// The scenarios that loaded, sorted by scenario name (the runner's order).
  std::vector<Problem> scenarios;
  /// One message per skipped input, naming the file and what is wrong with it (unreadable,
  /// invalid, missing argument). A run reports these and exits non-zero.
  std::vector<std::string> bad_files;
  /// One message per scenario name that more than one file holds, naming every such file
  /// (duplicateNameMessages). Results are keyed by scenario name: `run` and `list` refuse such a
  /// corpus (`scenarios` holds the first file's scenario of each name).
  std::vector<std::string> duplicate_names;
  /// corpusVersion() of the files that loaded.
  std::string version;
};

/// Every scenario file the arguments name: a directory gives its *.json files (recursively,
/// skipping names that start with '.'), a file is taken as given. Sorted by relative name, then
/// path. An argument that does not exist is added to `bad_files`.
std::vector<CorpusFile> collectCorpusFiles(const std::vector<std::filesystem::path>& arguments,
                                           std::vector<std::string>& bad_files);

/// "sha256:" + the first 16 hex digits of SHA-256 over the (relative name, content) pairs sorted
/// by name then content, each encoded as name NUL size NUL content so that no two different
/// corpora encode alike. Renaming, editing, adding or removing a file changes it.
std::string corpusVersion(std::vector<std::pair<std::string, std::string>> named_contents);

/// "scenario name 'alpha' is held by 2 files: a/x.json, b/x.json (field 'name' must be unique in a
/// corpus: results are keyed by it)", one per name held by more than one file, given the (name,
/// file) of every scenario that loaded, in corpus order; empty when the names are unique.
std::vector<std::string> duplicateNameMessages(
    const std::vector<std::pair<std::string, std::string>>& name_and_file);

/// Collects, reads and parses every file. Bad files are reported by name in `bad_files` and
/// skipped; scenario names held by more than one file are reported in `duplicate_names`. Never
/// fails as a whole: an empty corpus is an empty `scenarios`.
Corpus loadCorpus(const std::vector<std::filesystem::path>& arguments);

}  // namespace smoothbench
