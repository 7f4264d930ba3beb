#pragma once
// Atomic replacement of output files (DESIGN.md, "Outputs"): every output is
// written under a temporary name in the same directory, flushed to disk, then
// renamed over the target. rename(2) within one file system is atomic, so a run
// killed at any moment leaves either the previous file or the new one, never a
// truncated mix. A killed run may leave its hidden temporary behind
// (".<stem>.tmp-<pid>-<tag><extension>"); it is never read by anything.
//
// Every failure (missing or read-only directory, full disk, failed rename)
// throws InputError naming the target path and the operating system's reason.

#include <filesystem>
#include <functional>
#include <ostream>
#include <streambuf>
#include <string_view>
#include <vector>

namespace oversea {

/// Writes `content` to `path` atomically (temporary, fsync, rename).
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Replaces `path` atomically with a file written by `writer`, for libraries
/// (VTK) that write by file name: `writer` writes the temporary it is given,
/// which is then fsync'd and renamed to `path`. If `writer` throws, the
/// temporary is removed, `path` is untouched and the exception propagates.
void replace_file_atomically(
    const std::filesystem::path& path,
    const std::function<void(const std::filesystem::path& temporary)>& writer);

/// An output stream to a temporary next to `path`; commit() makes it `path`.
/// Destruction without commit() removes the temporary and leaves `path` as it was.
class AtomicFile : public std::ostream {
 public:
  /// Creates the temporary; throws InputError if the directory cannot take it.
  explicit AtomicFile(const std::filesystem::path& path);
  /// Removes the temporary unless commit() succeeded.
  ~AtomicFile() override;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Flushes, fsyncs and renames the temporary to the target path. Throws
  /// InputError if any write failed (e.g. disk full) or the rename fails; the
  /// target is then unchanged. The stream accepts no output afterwards.
  void commit();

  /// The file this stream will replace.
  const std::filesystem::path& path() const { return m_path; }
  /// The temporary being written (exists until commit or destruction).
  const std::filesystem::path& temporary() const { return m_temporary; }

 private:
  // Buffered writes to a POSIX descriptor: std::ofstream cannot fsync, and a
  // write error must keep its errno for the message.
  class DescriptorBuffer : public std::streambuf {
   public:
    DescriptorBuffer();
    /// Directs output to `fd` (not owned: AtomicFile closes it).
    void attach(int fd);
    /// Writes out the buffer; false (with error() set) on failure.
    bool flush_all();
    /// errno of the first failed write, or 0.
    int error() const { return m_error; }

   protected:
    int_type overflow(int_type ch) override;
    int sync() override;
    std::streamsize xsputn(const char* data, std::streamsize n) override;

   private:
    bool write_out(const char* data, std::size_t n);
    int m_fd = -1;
    int m_error = 0;
    std::vector<char> m_buffer;
  };

  std::filesystem::path m_path;
  std::filesystem::path m_temporary;
  int m_fd = -1;
  DescriptorBuffer m_buffer;
  bool m_committed = false;

  // Closes and removes the temporary; never throws (used on failure paths).
  void discard() noexcept;
};

}  // namespace oversea
