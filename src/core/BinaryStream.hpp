#pragma once
// Raw binary records for checkpoints: values and arrays appended to a byte
// buffer, read back with every size checked. Same machine and build only (no
// byte swapping): a checkpoint restarts the run that wrote it, bit for bit.

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace oversea {

/// Appends trivially copyable values and vectors of them to a byte string.
class BinaryWriter {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    m_bytes.append(p, sizeof(T));
  }
  /// The size, then the elements.
  template <class T>
  void vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value(static_cast<std::uint64_t>(v.size()));
    if (!v.empty())
      m_bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  /// A tag read back by BinaryReader::expect_tag, so a misread layout fails
  /// at the first record out of place rather than as garbage values.
  void tag(const std::string& name) {
    value(static_cast<std::uint32_t>(name.size()));
    m_bytes.append(name);
  }
  const std::string& bytes() const { return m_bytes; }

 private:
  std::string m_bytes;
};

/// Reads what a BinaryWriter wrote. Every read checks the remaining size and
/// throws InputError naming `source` (the file) on truncation or mismatch.
class BinaryReader {
 public:
  BinaryReader(std::string bytes, std::string source)
      : m_bytes(std::move(bytes)), m_source(std::move(source)) {}

  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  /// Reads a vector into `v`, which must already have the expected size (the
  /// checkpoint must come from the same grid and partition); `what` names it.
  template <class T>
  void vector_into(std::vector<T>& v, const std::string& what) {
    const auto n = value<std::uint64_t>();
    if (n != v.size())
      fail(what + " has " + std::to_string(n) + " entries, this run expects " +
           std::to_string(v.size()));
    if (n > 0)
      std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));
  }
  /// Reads a vector of any size.
  template <class T>
  std::vector<T> vector() {
    const auto n = value<std::uint64_t>();
    if (n > remaining() / sizeof(T))
      fail("truncated (a list of " + std::to_string(n) + " entries does not fit)");
    std::vector<T> v(n);
    if (n > 0)
      std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));
    return v;
  }
  void expect_tag(const std::string& name);
  /// Throws unless everything was read.
  void expect_end() const;
  std::size_t remaining() const { return m_bytes.size() - m_position; }

 private:
  std::string m_bytes;
  std::string m_source;
  std::size_t m_position = 0;

  const char* take(std::size_t n);
  [[noreturn]] void fail(const std::string& what) const;
};

}  // namespace oversea
