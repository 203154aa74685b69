#include "grainshock/io/durable_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "grainshock/core/error.hpp"
#include "grainshock/core/human_bytes.hpp"

namespace grainshock {

namespace fs = std::filesystem;

namespace {

std::string directory_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

// Writes all of `size` bytes, retrying short writes and EINTR; returns 0 or errno.
int write_all(int fd, const char* p, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return 0;
}

void fsync_directory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;  // the rename already happened; a directory fsync is best effort
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string describe_write_failure(int err, size_t needed, const std::string& dir) {
  std::string msg = std::strerror(err);
  msg += " (needs " + human_bytes(static_cast<double>(needed));
  struct statvfs fsinfo;
  if (::statvfs(dir.c_str(), &fsinfo) == 0)
    msg += "; " + human_bytes(static_cast<double>(fsinfo.f_bavail) * fsinfo.f_frsize) + " free in " + dir;
  if (err == EFBIG) msg += "; the process file-size limit (ulimit -f) was reached";
  return msg + ")";
}

void write_file_durably(const std::string& path, const void* bytes, size_t size, const std::string& what) {
  const std::string tmp = path + ".tmp";
  const std::string dir = directory_of(path);
  auto fail = [&](int err, int fd) {
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    throw RunError("cannot write the " + what + " " + path + ": " + describe_write_failure(err, size, dir) +
                   "; earlier output files are complete");
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(errno, -1);
  if (const int err = write_all(fd, static_cast<const char*>(bytes), size)) fail(err, fd);
  if (::fsync(fd) != 0) fail(errno, fd);
  if (::close(fd) != 0) fail(errno, -1);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail(errno, -1);
  fsync_directory(dir);
}

void publish_durably(const std::string& temporary, const std::string& path, const std::string& what) {
  const std::string dir = directory_of(path);
  auto fail = [&](int err, int fd) {
    if (fd >= 0) ::close(fd);
    std::error_code ec;
    const auto size = fs::file_size(temporary, ec);
    ::unlink(temporary.c_str());
    throw RunError("cannot write the " + what + " " + path + ": " +
                   describe_write_failure(err, ec ? 0 : static_cast<size_t>(size), dir) +
                   "; earlier output files are complete");
  };
  const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(errno, -1);
  if (::fsync(fd) != 0) fail(errno, fd);
  if (::close(fd) != 0) fail(errno, -1);
  if (::rename(temporary.c_str(), path.c_str()) != 0) fail(errno, -1);
  fsync_directory(dir);
}

void write_file_durably(const std::string& path, const std::string& text, const std::string& what) {
  write_file_durably(path, text.data(), text.size(), what);
}

std::vector<std::string> remove_stale_temporaries(const std::string& dir) {
  std::vector<std::string> removed;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const fs::path& p = entry.path();
    if (p.extension() != ".tmp" || !entry.is_regular_file(ec)) continue;
    if (fs::remove(p, ec)) removed.push_back(p.filename().string());
  }
  return removed;
}

LineAppender::LineAppender(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw RunError("cannot write " + path_ + ": " + describe_write_failure(errno, 0, directory_of(path_)));
}

LineAppender::LineAppender(std::string path, long long keep_bytes) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0)
    throw RunError("cannot reopen " + path_ + " to continue it: " + describe_write_failure(errno, 0, directory_of(path_)));
  struct stat st;
  if (::fstat(fd_, &st) != 0 || st.st_size < keep_bytes)
    throw RunError(path_ + " is shorter (" + std::to_string(::fstat(fd_, &st) == 0 ? st.st_size : 0) +
                   " bytes) than when the checkpoint was written (" + std::to_string(keep_bytes) +
                   " bytes): it was changed since; restore it or start the run afresh");
  if (::ftruncate(fd_, keep_bytes) != 0)
    throw RunError("cannot cut " + path_ + " back to the checkpoint: " +
                   describe_write_failure(errno, 0, directory_of(path_)));
  size_ = keep_bytes;
}

LineAppender::~LineAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void LineAppender::append(const std::string& line) {
  const int err = write_all(fd_, line.data(), line.size());
  if (err == 0) {
    size_ += static_cast<long long>(line.size());
    return;
  }
  // Cut a partial line back so that readers never see half a row.
  // If even the cut fails, the error below is still what the user needs.
  const int cut = ::ftruncate(fd_, size_);
  (void)cut;
  throw RunError("cannot write " + path_ + ": " + describe_write_failure(err, line.size(), directory_of(path_)) +
                 "; its earlier rows are complete");
}

}  // namespace grainshock
