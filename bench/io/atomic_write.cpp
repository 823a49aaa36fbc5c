#include "bench/io/atomic_write.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

namespace smoothbench {

Status writeFileAtomically(const std::filesystem::path& file, std::string_view content) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path parent = file.has_parent_path() ? file.parent_path() : fs::path(".");
  fs::create_directories(parent, error);
  if (error) {
    return Error{"cannot create directory '" + parent.string() + "': " + error.message()};
  }
  // Unique per process and per call, so concurrent writers (threads, shards sharing a directory by
  // mistake) never share a temporary file.
  static std::atomic<unsigned> counter{0};
  // Built by appending (GCC 12 gives a false -Wrestrict on "." + std::string at -O2).
  std::string temporary_name = ".";
  temporary_name.append(file.filename().string());
  temporary_name.append(".tmp-");
  temporary_name.append(std::to_string(::getpid()));
  temporary_name.append("-");
  temporary_name.append(std::to_string(counter.fetch_add(1)));
  const fs::path temporary = parent / temporary_name;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      return Error{"cannot open '" + temporary.string() + "' for writing: " + std::strerror(errno)};
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(temporary, error);
      return Error{"cannot write '" + temporary.string() + "' (disk full?)"};
    }
  }
  fs::rename(temporary, file, error);
  if (error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    return Error{"cannot rename '" + temporary.string() + "' to '" + file.string() +
                 "': " + error.message()};
  }
  return okStatus();
}

Expected<std::string> readWholeFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return Error{"cannot open '" + file.string() + "': " + std::strerror(errno)};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{"cannot read '" + file.string() + "'"};
  return text.str();
}

}  // namespace smoothbench
