#include "core/AtomicFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <random>
#include <string>
#include <system_error>

#include "core/Error.hpp"

namespace oversea {
namespace {

constexpr std::size_t buffer_size = std::size_t{1} << 16;

std::string os_reason(int error) {
  return std::generic_category().message(error);
}

std::filesystem::path directory_of(const std::filesystem::path& path) {
  const std::filesystem::path parent = path.parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

[[noreturn]] void throw_write_error(const std::filesystem::path& path, const std::string& action,
                                    int error) {
  throw InputError("cannot write '" + path.string() + "': " + action +
                   " failed: " + os_reason(error));
}

struct Temporary {
  std::filesystem::path path;
  int fd = -1;
};

// Creates a fresh temporary next to `path`. The name is hidden (leading dot) so
// file dialogs and globs such as *.vtu skip it, and keeps the target's
// extension last for libraries that choose a format by extension. O_EXCL plus
// a random tag keeps concurrent writers (ranks, threads) of the same target
// apart without any shared counter.
Temporary create_temporary(const std::filesystem::path& path) {
  const std::filesystem::path name = path.filename();
  if (name.empty() || name == "." || name == "..") {
    throw InputError("cannot write '" + path.string() + "': not a file name");
  }
  const std::filesystem::path directory = directory_of(path);
  std::random_device entropy;
  int last_error = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    char tag[16];
    std::snprintf(tag, sizeof tag, "%08x", static_cast<unsigned>(entropy()));
    const std::string temporary_name = "." + name.stem().string() + ".tmp-" +
                                       std::to_string(::getpid()) + "-" + tag +
                                       name.extension().string();
    Temporary t{directory / temporary_name, -1};
    t.fd = ::open(t.path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (t.fd >= 0)
      return t;
    last_error = errno;
    if (last_error != EEXIST)
      break;
  }
  throw_write_error(path, "creating a temporary file in directory '" + directory.string() + "'",
                    last_error);
}

// Makes the rename itself durable. Best effort: some file systems refuse
// fsync on directories (EINVAL), and by now the replacement is already atomic
// and visible, so a failure here must not turn a good write into an error.
void sync_directory(const std::filesystem::path& path) noexcept {
  const int fd = ::open(directory_of(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0)
    return;
  ::fsync(fd);
  ::close(fd);
}

// fsync and close `fd`, then rename `temporary` over `path`; removes the
// temporary and throws on failure.
void finish(int fd, const std::filesystem::path& temporary, const std::filesystem::path& path) {
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    ::unlink(temporary.c_str());
    throw_write_error(path, "flushing to disk", error);
  }
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw_write_error(path, "closing the temporary '" + temporary.string() + "'", error);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw_write_error(path, "renaming the temporary '" + temporary.string() + "' to it", error);
  }
  sync_directory(path);
}

}  // namespace

AtomicFile::DescriptorBuffer::DescriptorBuffer() : m_buffer(buffer_size) {
  setp(m_buffer.data(), m_buffer.data() + m_buffer.size());
}

void AtomicFile::DescriptorBuffer::attach(int fd) {
  m_fd = fd;
}

bool AtomicFile::DescriptorBuffer::write_out(const char* data, std::size_t n) {
  if (m_error != 0)
    return false;
  if (m_fd < 0) {
    m_error = EBADF;
    return false;
  }
  while (n > 0) {
    const ssize_t written = ::write(m_fd, data, n);
    if (written < 0) {
      if (errno == EINTR)
        continue;
      m_error = errno;
      return false;
    }
    data += written;
    n -= static_cast<std::size_t>(written);
  }
  return true;
}

bool AtomicFile::DescriptorBuffer::flush_all() {
  const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
  const bool ok = write_out(pbase(), n);
  setp(m_buffer.data(), m_buffer.data() + m_buffer.size());
  return ok;
}

AtomicFile::DescriptorBuffer::int_type AtomicFile::DescriptorBuffer::overflow(int_type ch) {
  if (!flush_all())
    return traits_type::eof();
  if (!traits_type::eq_int_type(ch, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(ch);
    pbump(1);
  }
  return traits_type::not_eof(ch);
}

int AtomicFile::DescriptorBuffer::sync() {
  return flush_all() ? 0 : -1;
}

std::streamsize AtomicFile::DescriptorBuffer::xsputn(const char* data, std::streamsize n) {
  if (n <= epptr() - pptr()) {
    traits_type::copy(pptr(), data, static_cast<std::size_t>(n));
    pbump(static_cast<int>(n));
    return n;
  }
  // Large blocks bypass the buffer instead of being copied through it.
  if (!flush_all() || !write_out(data, static_cast<std::size_t>(n)))
    return 0;
  return n;
}

AtomicFile::AtomicFile(const std::filesystem::path& path) : std::ostream(nullptr), m_path(path) {
  Temporary t = create_temporary(path);
  m_temporary = std::move(t.path);
  m_fd = t.fd;
  m_buffer.attach(m_fd);
  rdbuf(&m_buffer);  // also clears the badbit set by the null buffer above
}

AtomicFile::~AtomicFile() {
  if (!m_committed)
    discard();
}

void AtomicFile::discard() noexcept {
  if (m_fd >= 0) {
    ::close(m_fd);
    m_fd = -1;
  }
  if (!m_temporary.empty()) {
    ::unlink(m_temporary.c_str());
  }
  setstate(std::ios::badbit);
}

void AtomicFile::commit() {
  if (m_committed || m_fd < 0) {
    throw std::logic_error("AtomicFile::commit: '" + m_path.string() +
                           "' was already committed or discarded");
  }
  const bool flushed = m_buffer.flush_all();
  if (!flushed || fail()) {
    // A failed write is reported with its errno; a stream that failed for
    // another reason (a formatting error) has none to report.
    const int error = m_buffer.error() != 0 ? m_buffer.error() : EIO;
    discard();
    throw_write_error(m_path, "writing the temporary '" + m_temporary.string() + "'", error);
  }
  const int fd = m_fd;
  m_fd = -1;  // finish() closes it and removes the temporary on failure
  try {
    finish(fd, m_temporary, m_path);
  } catch (...) {
    setstate(std::ios::badbit);
    throw;
  }
  m_committed = true;
  setstate(std::ios::badbit);  // nothing may be written after the rename
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  AtomicFile file(path);
  file.write(content.data(), static_cast<std::streamsize>(content.size()));
  file.commit();
}

void replace_file_atomically(
    const std::filesystem::path& path,
    const std::function<void(const std::filesystem::path& temporary)>& writer) {
  Temporary t = create_temporary(path);
  // The writer opens the file by name itself; our descriptor only reserved it.
  ::close(t.fd);
  try {
    writer(t.path);
  } catch (...) {
    ::unlink(t.path.c_str());
    throw;
  }
  // Reopen to fsync what the writer wrote, whether it truncated our file or
  // replaced it with a new one of the same name.
  const int fd = ::open(t.path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    ::unlink(t.path.c_str());
    throw_write_error(path, "reopening the temporary '" + t.path.string() + "' after writing it",
                      error);
  }
  finish(fd, t.path, path);
}

}  // namespace oversea
