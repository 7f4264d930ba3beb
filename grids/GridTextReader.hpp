#pragma once
// Reading of ASCII grid files (formatted Plot3D, Gmsh .msh) with the position
// of every value kept for messages: each error names the file and the line,
// e.g. "hull.msh:57: $Nodes: node tag 12 listed twice".

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/Types.hpp"

namespace oversea {

/// A part of a message given as text or as a callable that returns it, so
/// loops over millions of values build their messages only when they fail.
template <class What>
std::string message_text(const What& what) {
  if constexpr (std::is_invocable_v<const What&>)
    return what();
  else
    return std::string(what);
}

/// Parses an integer token ('+' allowed); nullopt if it is not one.
std::optional<std::int64_t> parse_integer(std::string_view token);

/// Parses a finite real token ('+' and Fortran 'D' exponents allowed);
/// nullopt if it is not one.
std::optional<Real> parse_real(std::string_view token);

/// The whole content of a grid file. Throws InputError naming `path` when the
/// file cannot be read (missing, a directory, no permission).
std::string read_grid_file(const std::filesystem::path& path);

/// Walks a text by lines and by whitespace-separated tokens. Lines are
/// counted from 1; the text is owned, so views returned stay valid as long as
/// the reader lives.
class GridTextReader {
 public:
  /// `file` is the name used in messages (the path as the user gave it).
  GridTextReader(std::string text, std::string file);

  /// Moves to the next line that holds a token and splits it into tokens;
  /// false at the end of the text. Discards what is left of the current line.
  bool next_line();
  /// Every token of the current line.
  const std::vector<std::string_view>& tokens() const { return m_tokens; }
  /// The current line as written (without its line break).
  std::string_view line_text() const { return m_line_text; }

  /// The next token, crossing line ends (free-form data such as a Plot3D
  /// block's coordinates); false at the end of the text. A line read by
  /// next_line() counts as read: this goes on with the line after it.
  bool next_token(std::string_view& token);

  /// A label put after the position in every message, e.g. the section
  /// being read ("$Nodes"); empty for none.
  void set_context(std::string context) { m_context = std::move(context); }

  /// Line number of the current line (0 before the first).
  int line() const { return m_line; }
  /// "file:line" of the current line, or "file" before the first line.
  std::string where() const;
  /// Throws InputError("file:line: context: " + what).
  [[noreturn]] void fail(const std::string& what) const;

  /// Parses an integer token; fails naming `what` (text, or a callable
  /// returning it) unless it is one in [low, high].
  template <class What>
  std::int64_t integer(std::string_view token, const What& what, std::int64_t low = INT64_MIN,
                       std::int64_t high = INT64_MAX) const {
    const auto value = parse_integer(token);
    if (!value || *value < low || *value > high)
      fail_integer(token, message_text(what), low, high);
    return *value;
  }
  /// Parses a finite real token; fails naming `what` (text, or a callable
  /// returning it) unless it is one.
  template <class What>
  Real real(std::string_view token, const What& what) const {
    const auto value = parse_real(token);
    if (!value)
      fail("expected " + message_text(what) + " (a finite number), got '" + std::string(token) +
           "'");
    return *value;
  }

  /// Bytes not yet read, to check announced counts before allocating for them.
  std::size_t remaining_bytes() const { return m_text.size() - m_position; }

 private:
  std::string m_text;
  std::string m_file;
  std::string m_context;
  std::size_t m_position = 0;  // start of the next line
  int m_line = 0;
  std::string_view m_line_text;
  std::vector<std::string_view> m_tokens;
  std::size_t m_next_token = 0;  // index into m_tokens for next_token()

  [[noreturn]] void fail_integer(std::string_view token, const std::string& what, std::int64_t low,
                                 std::int64_t high) const;
};

}  // namespace oversea
