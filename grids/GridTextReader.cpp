#include "grids/GridTextReader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/Error.hpp"

namespace oversea {

std::string read_grid_file(const std::filesystem::path& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> stream(std::fopen(path.c_str(), "rb"),
                                                         &std::fclose);
  if (!stream)
    throw InputError("cannot read grid file '" + path.string() + "': " + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  std::size_t n_read = 0;
  while ((n_read = std::fread(buffer, 1, sizeof buffer, stream.get())) > 0)
    text.append(buffer, n_read);
  // fopen succeeds on a directory; the read then fails with EISDIR.
  if (std::ferror(stream.get()))
    throw InputError("cannot read grid file '" + path.string() + "': " + std::strerror(errno));
  return text;
}

GridTextReader::GridTextReader(std::string text, std::string file)
    : m_text(std::move(text)), m_file(std::move(file)) {}

bool GridTextReader::next_line() {
  m_tokens.clear();
  m_next_token = 0;
  while (m_position < m_text.size()) {
    std::size_t end = m_text.find('\n', m_position);
    if (end == std::string::npos)
      end = m_text.size();
    std::string_view line(m_text.data() + m_position, end - m_position);
    m_position = std::min(end + 1, m_text.size());
    ++m_line;
    if (!line.empty() && line.back() == '\r')
      line.remove_suffix(1);
    m_line_text = line;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])))
        ++i;
      const std::size_t start = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])))
        ++i;
      if (i > start)
        m_tokens.push_back(line.substr(start, i - start));
    }
    // The line is taken whole: next_token() goes on after it.
    m_next_token = m_tokens.size();
    if (!m_tokens.empty())
      return true;
  }
  m_position = m_text.size();
  return false;
}

bool GridTextReader::next_token(std::string_view& token) {
  while (m_next_token >= m_tokens.size()) {
    if (!next_line())
      return false;
    m_next_token = 0;
  }
  token = m_tokens[m_next_token++];
  return true;
}

std::string GridTextReader::where() const {
  return m_line > 0 ? m_file + ":" + std::to_string(m_line) : m_file;
}

void GridTextReader::fail(const std::string& what) const {
  throw InputError(where() + ": " + (m_context.empty() ? what : m_context + ": " + what));
}

std::optional<std::int64_t> parse_integer(std::string_view token) {
  if (!token.empty() && token.front() == '+')
    token.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (token.empty() || error != std::errc() || end != token.data() + token.size())
    return std::nullopt;
  return value;
}

std::optional<Real> parse_real(std::string_view token) {
  // Fortran writes exponents as 1.0D+00 and may lead with '+'; from_chars
  // takes neither, so a short copy is normalised first.
  char buffer[64];
  if (!token.empty() && token.front() == '+')
    token.remove_prefix(1);
  if (token.empty() || token.size() >= sizeof buffer)
    return std::nullopt;
  for (std::size_t i = 0; i < token.size(); ++i)
    buffer[i] = (token[i] == 'D' || token[i] == 'd') ? 'e' : token[i];
  Real value = 0;
  const auto [end, error] = std::from_chars(buffer, buffer + token.size(), value);
  if (error != std::errc() || end != buffer + token.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

void GridTextReader::fail_integer(std::string_view token, const std::string& what, std::int64_t low,
                                  std::int64_t high) const {
  const auto value = parse_integer(token);
  if (!value)
    fail("expected " + what + " (an integer), got '" + std::string(token) + "'");
  fail(what + " is " + std::to_string(*value) + "; expected " +
       (high == INT64_MAX ? "at least " + std::to_string(low)
                          : std::to_string(low) + " to " + std::to_string(high)));
}

}  // namespace oversea
