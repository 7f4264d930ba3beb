#pragma once
// Minimal JSON value for machine-readable outputs (summary.json). Objects keep
// insertion order so files diff cleanly between runs.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace oversea {

/// A JSON value: null, bool, number, string, array or (ordered) object.
class Json {
 public:
  using Array = std::vector<Json>;
  using Object = std::vector<std::pair<std::string, Json>>;

  Json() = default;
  Json(std::nullptr_t) {}
  Json(bool b) : m_value(b) {}
  Json(double d) : m_value(d) {}
  Json(int i) : m_value(static_cast<double>(i)) {}
  Json(long i) : m_value(static_cast<double>(i)) {}
  Json(long long i) : m_value(static_cast<double>(i)) {}
  Json(unsigned long i) : m_value(static_cast<double>(i)) {}
  Json(const char* s) : m_value(std::string(s)) {}
  Json(std::string s) : m_value(std::move(s)) {}
  Json(Array a) : m_value(std::move(a)) {}
  Json(Object o) : m_value(std::move(o)) {}

  /// An empty object.
  static Json object() { return Json(Object{}); }
  /// An empty array.
  static Json array() { return Json(Array{}); }

  /// Member `key` of an object, created (as null) if absent; replaces in place.
  Json& operator[](const std::string& key);
  /// Appends to an array.
  void push_back(Json value);
  /// True for an object holding `key`.
  bool contains(const std::string& key) const;

  /// Parses JSON text; throws InputError naming `source` and the line of the
  /// first syntax error.
  static Json parse(const std::string& text, const std::string& source);

  bool is_number() const { return std::holds_alternative<double>(m_value); }
  bool is_string() const { return std::holds_alternative<std::string>(m_value); }
  bool is_array() const { return std::holds_alternative<Array>(m_value); }
  bool is_object() const { return std::holds_alternative<Object>(m_value); }
  /// The number (throws std::logic_error unless is_number()).
  double number() const;
  /// The string (throws std::logic_error unless is_string()).
  const std::string& string() const;
  /// The elements (throws std::logic_error unless is_array()).
  const Array& array_items() const;
  /// Member `key` of an object; throws InputError naming the key if absent.
  const Json& at(const std::string& key) const;

  /// Serialises with `indent` spaces per level (0: one line). Non-finite
  /// numbers become null, since JSON has no NaN or infinity.
  std::string dump(int indent = 2) const;

 private:
  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> m_value = nullptr;
  void write(std::string& out, int indent, int level) const;
};

}  // namespace oversea
