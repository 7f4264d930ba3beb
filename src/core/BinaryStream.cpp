#include "core/BinaryStream.hpp"

#include "core/Error.hpp"

namespace oversea {

const char* BinaryReader::take(std::size_t n) {
  if (n > remaining())
    fail("truncated: " + std::to_string(n) + " bytes wanted at offset " +
         std::to_string(m_position) + ", " + std::to_string(remaining()) + " left");
  const char* p = m_bytes.data() + m_position;
  m_position += n;
  return p;
}

void BinaryReader::expect_tag(const std::string& name) {
  const auto n = value<std::uint32_t>();
  const std::string found = n <= remaining() ? std::string(take(n), n) : std::string();
  if (found != name)
    fail("expected record '" + name + "' at offset " + std::to_string(m_position) + ", found '" +
         found.substr(0, 40) + "'");
}

void BinaryReader::expect_end() const {
  if (remaining() != 0)
    fail(std::to_string(remaining()) + " bytes left over after the last record");
}

void BinaryReader::fail(const std::string& what) const {
  throw InputError(m_source + ": not a checkpoint this run can read: " + what);
}

}  // namespace oversea
