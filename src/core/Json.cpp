#include "core/Json.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "core/Error.hpp"

namespace oversea {
namespace {
void write_string(std::string& out, const std::string& s) {
  out += '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  out += '"';
}

void write_number(std::string& out, double d) {
  if (!std::isfinite(d)) {
    out += "null";
    return;
  }
  // Shortest representation that reads back to the same double.
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, d);
  out.append(buf, result.ptr);
}
}  // namespace

namespace {

// Recursive-descent reader for the reference-data files (RFC 8259 subset:
// everything but \u escapes beyond ASCII).
class Reader {
 public:
  Reader(const std::string& text, const std::string& source) : m_text(text), m_source(source) {}

  Json document() {
    Json value = parse_value();
    skip_space();
    if (m_pos != m_text.size())
      fail("unexpected text after the JSON value");
    return value;
  }

 private:
  const std::string& m_text;
  const std::string& m_source;
  std::size_t m_pos = 0;

  [[noreturn]] void fail(const std::string& what) const {
    const auto line =
        1 + std::count(m_text.begin(), m_text.begin() + static_cast<std::ptrdiff_t>(m_pos), '\n');
    throw InputError(m_source + ":" + std::to_string(line) + ": malformed JSON: " + what);
  }
  void skip_space() {
    while (m_pos < m_text.size() && std::isspace(static_cast<unsigned char>(m_text[m_pos])))
      ++m_pos;
  }
  bool consume(char c) {
    skip_space();
    if (m_pos < m_text.size() && m_text[m_pos] == c) {
      ++m_pos;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!consume(c))
      fail(std::string("expected '") + c + "'");
  }
  std::string parse_string() {
    expect('"');
    std::string out;
    while (m_pos < m_text.size() && m_text[m_pos] != '"') {
      char c = m_text[m_pos++];
      if (c == '\\') {
        if (m_pos >= m_text.size())
          fail("unfinished escape");
        const char e = m_text[m_pos++];
        switch (e) {
          case 'n':
            c = '\n';
            break;
          case 't':
            c = '\t';
            break;
          case 'r':
            c = '\r';
            break;
          case 'b':
            c = '\b';
            break;
          case 'f':
            c = '\f';
            break;
          case 'u': {
            if (m_pos + 4 > m_text.size())
              fail("short \\u escape");
            c = static_cast<char>(std::stoi(m_text.substr(m_pos, 4), nullptr, 16) & 0x7f);
            m_pos += 4;
            break;
          }
          default:
            c = e;
        }
      }
      out += c;
    }
    expect('"');
    return out;
  }
  Json parse_value() {
    skip_space();
    if (m_pos >= m_text.size())
      fail("unexpected end of text");
    const char c = m_text[m_pos];
    if (c == '{') {
      ++m_pos;
      Json obj = Json::object();
      if (consume('}'))
        return obj;
      do {
        skip_space();
        const std::string key = parse_string();
        expect(':');
        obj[key] = parse_value();
      } while (consume(','));
      expect('}');
      return obj;
    }
    if (c == '[') {
      ++m_pos;
      Json arr = Json::array();
      if (consume(']'))
        return arr;
      do {
        arr.push_back(parse_value());
      } while (consume(','));
      expect(']');
      return arr;
    }
    if (c == '"')
      return Json(parse_string());
    if (m_text.compare(m_pos, 4, "true") == 0)
      return m_pos += 4, Json(true);
    if (m_text.compare(m_pos, 5, "false") == 0)
      return m_pos += 5, Json(false);
    if (m_text.compare(m_pos, 4, "null") == 0)
      return m_pos += 4, Json(nullptr);
    double value = 0;
    const auto result =
        std::from_chars(m_text.data() + m_pos, m_text.data() + m_text.size(), value);
    if (result.ec != std::errc())
      fail("expected a value");
    m_pos = static_cast<std::size_t>(result.ptr - m_text.data());
    return Json(value);
  }
};

}  // namespace

Json Json::parse(const std::string& text, const std::string& source) {
  return Reader(text, source).document();
}

double Json::number() const {
  if (const auto* d = std::get_if<double>(&m_value))
    return *d;
  throw std::logic_error("Json: not a number");
}

const std::string& Json::string() const {
  if (const auto* s = std::get_if<std::string>(&m_value))
    return *s;
  throw std::logic_error("Json: not a string");
}

const Json::Array& Json::array_items() const {
  if (const auto* a = std::get_if<Array>(&m_value))
    return *a;
  throw std::logic_error("Json: not an array");
}

const Json& Json::at(const std::string& key) const {
  if (const auto* obj = std::get_if<Object>(&m_value)) {
    for (const auto& [k, v] : *obj) {
      if (k == key)
        return v;
    }
  }
  throw InputError("JSON: missing key '" + key + "'");
}

Json& Json::operator[](const std::string& key) {
  if (std::holds_alternative<std::nullptr_t>(m_value))
    m_value = Object{};
  auto* obj = std::get_if<Object>(&m_value);
  if (!obj)
    throw std::logic_error("Json: operator[] on a value that is not an object");
  for (auto& [k, v] : *obj) {
    if (k == key)
      return v;
  }
  obj->emplace_back(key, Json());
  return obj->back().second;
}

void Json::push_back(Json value) {
  if (std::holds_alternative<std::nullptr_t>(m_value))
    m_value = Array{};
  auto* arr = std::get_if<Array>(&m_value);
  if (!arr)
    throw std::logic_error("Json: push_back on a value that is not an array");
  arr->push_back(std::move(value));
}

bool Json::contains(const std::string& key) const {
  const auto* obj = std::get_if<Object>(&m_value);
  if (!obj)
    return false;
  for (const auto& [k, v] : *obj) {
    if (k == key)
      return true;
  }
  return false;
}

std::string Json::dump(int indent) const {
  std::string out;
  write(out, indent, 0);
  if (indent > 0)
    out += '\n';
  return out;
}

void Json::write(std::string& out, int indent, int level) const {
  const auto newline = [&](int lvl) {
    if (indent > 0) {
      out += '\n';
      out.append(static_cast<std::size_t>(indent * lvl), ' ');
    }
  };
  if (std::holds_alternative<std::nullptr_t>(m_value)) {
    out += "null";
  } else if (const auto* b = std::get_if<bool>(&m_value)) {
    out += *b ? "true" : "false";
  } else if (const auto* d = std::get_if<double>(&m_value)) {
    write_number(out, *d);
  } else if (const auto* s = std::get_if<std::string>(&m_value)) {
    write_string(out, *s);
  } else if (const auto* a = std::get_if<Array>(&m_value)) {
    out += '[';
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (i)
        out += ',';
      newline(level + 1);
      (*a)[i].write(out, indent, level + 1);
    }
    if (!a->empty())
      newline(level);
    out += ']';
  } else if (const auto* o = std::get_if<Object>(&m_value)) {
    out += '{';
    for (std::size_t i = 0; i < o->size(); ++i) {
      if (i)
        out += ',';
      newline(level + 1);
      write_string(out, (*o)[i].first);
      out += indent > 0 ? ": " : ":";
      (*o)[i].second.write(out, indent, level + 1);
    }
    if (!o->empty())
      newline(level);
    out += '}';
  }
}

}  // namespace oversea
