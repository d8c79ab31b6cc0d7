#include "output/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <system_error>

namespace capsph {

namespace fs = std::filesystem;

namespace {

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

std::string errno_text(int error) { return std::generic_category().message(error); }

// Flushes a closed file's data to the device, so the rename never publishes a name whose data
// a crash could still lose.
void sync_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot reopen " + quoted(path) + ": " + errno_text(errno));
  const int rc = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (rc != 0)
    throw std::runtime_error("fsync of " + quoted(path) + " failed: " + errno_text(error));
}

// Makes the rename itself durable. Best effort: some file systems refuse fsync on directories,
// and the new file is complete and in place either way.
void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

void write_all(int fd, const fs::path& path, const char* data, std::size_t size) {
  std::size_t left = size;
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error("cannot write " + quoted(path) + ": " + errno_text(errno));
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

}  // namespace

fs::path temporary_path_for(const fs::path& final_path) {
  return final_path.parent_path() /
         ("." + final_path.filename().string() + ".tmp." + std::to_string(::getpid()));
}

void write_file_atomically(const fs::path& final_path,
                           const std::function<void(const fs::path&)>& write) {
  const fs::path temp = temporary_path_for(final_path);
  try {
    write(temp);
    sync_file(temp);
    std::error_code ec;
    fs::rename(temp, final_path, ec);
    if (ec) throw std::runtime_error("cannot rename " + quoted(temp) + " to it: " + ec.message());
  } catch (const std::exception& e) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw std::runtime_error("cannot write " + quoted(final_path) + ": " + e.what());
  }
  sync_directory(final_path.parent_path());
}

void write_bytes_atomically(const fs::path& final_path, const void* data, std::size_t size) {
  write_file_atomically(final_path, [data, size](const fs::path& temp) {
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
      throw std::runtime_error("cannot create " + quoted(temp) + ": " + errno_text(errno));
    try {
      write_all(fd, temp, static_cast<const char*>(data), size);
    } catch (...) {
      ::close(fd);
      throw;
    }
    // close() can report a deferred write error (NFS, quota): check it too.
    if (::close(fd) != 0)
      throw std::runtime_error("cannot close " + quoted(temp) + ": " + errno_text(errno));
  });
}

void ensure_directory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create directory " + quoted(dir) + ": " + ec.message());
  if (!fs::is_directory(dir, ec))
    throw std::runtime_error("cannot use " + quoted(dir) + " as a directory: " +
                             (ec ? ec.message() : std::string("not a directory")));
}

}  // namespace capsph
