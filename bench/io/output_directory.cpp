#include "bench/io/output_directory.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include "bench/io/atomic_write.hpp"

namespace smoothbench {
namespace {

// A manifest line we may act on: relative, no "." or ".." part, not the manifest itself.
bool isPlainRelativePath(const std::string& line) {
  if (line.empty() || line.front() == '/' || line == kOutputManifestName) return false;
  const std::filesystem::path path(line);
  if (path.is_absolute() || path.has_root_name()) return false;
  for (const auto& part : path) {
    if (part == "." || part == ".." || part.empty()) return false;
  }
  return true;
}

std::string manifestText(const std::set<std::string>& paths) {
  std::string text;
  for (const auto& path : paths) text += path + "\n";
  return text;
}

// Removes `dir/relative` when it is a regular file, then the folders it leaves empty below `dir`.
void removeOwnedFile(const std::filesystem::path& dir, const std::string& relative) {
  std::error_code error;
  const std::filesystem::path file = dir / relative;
  if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(file, error))) return;
  std::filesystem::remove(file, error);
  for (std::filesystem::path folder = std::filesystem::path(relative).parent_path();
       !folder.empty(); folder = folder.parent_path()) {
    if (!std::filesystem::is_empty(dir / folder, error) || error) return;
    std::filesystem::remove(dir / folder, error);
  }
}

}  // namespace

std::vector<std::string> readOutputManifest(const std::filesystem::path& dir) {
  std::vector<std::string> paths;
  std::ifstream in(dir / kOutputManifestName);
  std::string line;
  while (std::getline(in, line)) {
    if (isPlainRelativePath(line)) paths.push_back(line);
  }
  return paths;
}

Status writeOutputDirectory(const std::filesystem::path& dir, const std::vector<OutputFile>& files,
                            const std::vector<std::string>& keep) {
  const std::vector<std::string> old_list = readOutputManifest(dir);
  const std::set<std::string> old_paths(old_list.begin(), old_list.end());
  std::set<std::string> new_paths;
  for (const auto& file : files) new_paths.insert(file.relative.generic_string());
  for (const auto& path : keep) {
    if (old_paths.count(path)) new_paths.insert(path);
  }
  std::set<std::string> both = old_paths;
  both.insert(new_paths.begin(), new_paths.end());

  const std::filesystem::path manifest = dir / kOutputManifestName;
  if (auto status = writeFileAtomically(manifest, manifestText(both)); !status) return status;
  for (const auto& file : files) {
    if (auto status = writeFileAtomically(dir / file.relative, file.content); !status) {
      return status;
    }
  }
  for (const auto& path : old_paths) {
    if (!new_paths.count(path)) removeOwnedFile(dir, path);
  }
  return writeFileAtomically(manifest, manifestText(new_paths));
}

}  // namespace smoothbench
