#pragma once
// Output that a full disk, a file-size limit or a kill cannot leave torn:
// files are written whole to "<name>.tmp", flushed to the disk, then renamed;
// history.csv grows by whole lines only. Every failure is a RunError that
// names the file, the reason and the space it needed.
#include <string>
#include <vector>

namespace grainshock {

// Writes `bytes` to `path` atomically: a temporary beside it, fsync, rename,
// fsync of the directory. On failure the temporary is removed, an earlier
// file at `path` is left as it was, and a RunError is thrown. `what` names
// the file for the message ("snapshot", "XDMF index").
void write_file_durably(const std::string& path, const void* bytes, size_t size, const std::string& what);
void write_file_durably(const std::string& path, const std::string& text, const std::string& what);

// The same for a file already written whole at `temporary` (path + ".tmp",
// e.g. by every rank through MPI-IO): fsync, rename to `path`, fsync of the
// directory; on failure the temporary is removed and a RunError thrown.
void publish_durably(const std::string& temporary, const std::string& path, const std::string& what);

// Removes "*.tmp" files that a killed run left in `dir`; returns their names.
std::vector<std::string> remove_stale_temporaries(const std::string& dir);

// "No space left on device (needs 1.2 MB; 0.3 MB free in out/)" for a write
// of `needed` bytes into `dir` that failed with `err` (an errno value).
std::string describe_write_failure(int err, size_t needed, const std::string& dir);

// A file that grows by whole lines: each append is one write(2) of the whole
// line; a short write is cut back so the file always ends at a line boundary.
class LineAppender {
 public:
  explicit LineAppender(std::string path);  // creates or truncates
  // Reopens an existing file, cut back to its first `keep_bytes` bytes (a
  // run continued from a checkpoint); RunError where it is shorter.
  LineAppender(std::string path, long long keep_bytes);
  long long size() const { return size_; }
  ~LineAppender();
  LineAppender(const LineAppender&) = delete;
  LineAppender& operator=(const LineAppender&) = delete;
  void append(const std::string& line);  // `line` ends with '\n'

 private:
  std::string path_;
  int fd_ = -1;
  long long size_ = 0;
};

}  // namespace grainshock
