#include "atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace inundate::sim::io::detail {

namespace {

[[noreturn]] void throw_errno(const std::filesystem::path& path, std::string_view operation, int error) {
  throw std::runtime_error(path.string() + ": " + std::string(operation) + " failed (" + std::strerror(error) + ")");
}

// fsync of a file or directory; directories may refuse on some file systems, which is harmless.
void sync_path(const std::filesystem::path& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) {
    if (directory) return;
    throw_errno(path, "opening for fsync", errno);
  }
  const int rc = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (rc != 0 && !directory) throw_errno(path, "fsync", error);
}

}  // namespace

std::filesystem::path temp_path_for(const std::filesystem::path& path) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  return tmp;
}

void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& path, bool durable) {
  std::error_code ec;
  try {
    if (durable) sync_path(tmp, false);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": renaming " + tmp.filename().string() + " over it failed (" +
                             reason + ")");
  }
  if (durable) {
    const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    sync_path(dir, true);
  }
}

void write_text_atomically(const std::filesystem::path& path, std::string_view text) {
  const std::filesystem::path tmp = temp_path_for(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw_errno(path, "creating " + tmp.filename().string(), errno);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      const int error = errno;
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw_errno(path, "writing " + tmp.filename().string(), error != 0 ? error : EIO);
    }
  }
  commit_file(tmp, path, false);
}

}  // namespace inundate::sim::io::detail
