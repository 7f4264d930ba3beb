#include "core/Json.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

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
