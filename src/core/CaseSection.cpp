#include "core/CaseSection.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "core/ClosestMatch.hpp"
#include "core/Error.hpp"

namespace oversea {

using detail::CaseNode;
using detail::CaseOrigin;
using detail::CaseTree;

namespace {

/// Shortest text that reads back as `x` ("0.5", "1e-06"), locale-independent.
std::string format_number(double x) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

std::string location(const std::string& file, const CaseOrigin& origin) {
  if (!origin.override_text.empty()) {
    return "--set " + origin.override_text;
  }
  const std::string& from = origin.file.empty() ? file : origin.file;
  if (origin.line <= 0) {
    return from;
  }
  return from + ":" + std::to_string(origin.line) + ":" + std::to_string(origin.column);
}

std::string child_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

/// What a node holds, in the words of a "got …" message.
std::string describe(const CaseNode& node) {
  switch (node.kind) {
    case CaseNode::Kind::null:
      return "an empty value";
    case CaseNode::Kind::scalar:
      return "'" + node.text + "'";
    case CaseNode::Kind::sequence:
      return "a list of " + std::to_string(node.items.size()) +
             (node.items.size() == 1 ? " item" : " items");
    case CaseNode::Kind::mapping:
      return "a mapping";
  }
  return "?";
}

/// Throws the InputError "where: path: what" (no path part at the root).
[[noreturn]] void fail(const std::string& where, const std::string& path, const std::string& what) {
  throw InputError(where + ": " + (path.empty() ? std::string() : path + ": ") + what);
}

/// Where a key's value came from: the `--set` that replaced the value, if
/// any, else the key as written. Null values already carry their key's origin.
const CaseOrigin& entry_origin(const CaseNode::Entry& entry) {
  return entry.value->origin.override_text.empty() ? entry.key_origin : entry.value->origin;
}

CaseNode::Entry* find_entry(CaseNode& mapping, const std::string& key) {
  for (CaseNode::Entry& entry : mapping.entries) {
    if (entry.key == key) {
      return &entry;
    }
  }
  return nullptr;
}

/// Converts one node to a value of type T; `file` and `path` are for messages.
class ValueReader {
 public:
  ValueReader(const std::string& file, std::string path) : m_file(file), m_path(std::move(path)) {}

  template <CaseValue T>
  T read(const CaseNode& node, Range range) const {
    if constexpr (std::same_as<T, double>) {
      return read_double(node, range);
    } else if constexpr (std::same_as<T, int>) {
      return read_int(node, range);
    } else if constexpr (std::same_as<T, bool>) {
      require_no_range(range);
      return read_bool(node);
    } else if constexpr (std::same_as<T, std::string>) {
      require_no_range(range);
      return read_string(node);
    } else if constexpr (std::same_as<T, Vec3>) {
      if (node.kind != CaseNode::Kind::sequence || node.items.size() != 3) {
        type_error(node, "a list of 3 numbers");
      }
      Vec3 v;
      for (int i = 0; i < 3; ++i) {
        v[i] = element(i).read_double(*node.items[i], range);
      }
      return v;
    } else if constexpr (std::same_as<T, std::vector<double>>) {
      return read_list<double>(node, range, "a list of numbers");
    } else if constexpr (std::same_as<T, std::vector<int>>) {
      return read_list<int>(node, range, "a list of integers");
    } else {
      static_assert(std::same_as<T, std::vector<std::string>>);
      return read_list<std::string>(node, range, "a list of strings");
    }
  }

  [[noreturn]] void type_error(const CaseNode& node, const std::string& expected) const {
    fail(location(m_file, node.origin), m_path, "expected " + expected + ", got " + describe(node));
  }

  double read_double(const CaseNode& node, Range range) const {
    // from_chars rather than yaml-cpp's stream conversion: exact, locale-free,
    // and it rejects trailing junk such as "1.5m".
    double value = 0;
    if (!parse_number(node, value) || !std::isfinite(value)) {
      type_error(node, "a number");
    }
    check_range(node, value, range);
    return value;
  }

  int read_int(const CaseNode& node, Range range) const {
    int value = 0;
    if (!parse_number(node, value)) {
      type_error(node, "an integer");
    }
    check_range(node, value, range);
    return value;
  }

  bool read_bool(const CaseNode& node) const {
    // YAML 1.1 spellings, which yaml-cpp and most users' editors accept.
    static constexpr const char* yes[] = {"true", "True", "TRUE", "yes", "Yes",
                                          "YES",  "on",   "On",   "ON"};
    static constexpr const char* no[] = {"false", "False", "FALSE", "no", "No",
                                         "NO",    "off",   "Off",   "OFF"};
    if (node.kind == CaseNode::Kind::scalar) {
      for (const char* word : yes) {
        if (node.text == word) {
          return true;
        }
      }
      for (const char* word : no) {
        if (node.text == word) {
          return false;
        }
      }
    }
    type_error(node, "true or false");
  }

  std::string read_string(const CaseNode& node) const {
    if (node.kind != CaseNode::Kind::scalar) {
      type_error(node, "a string");
    }
    return node.text;
  }

 private:
  ValueReader element(std::size_t i) const {
    return ValueReader(m_file, m_path + "[" + std::to_string(i) + "]");
  }

  template <class Element>
  std::vector<Element> read_list(const CaseNode& node, Range range,
                                 const std::string& expected) const {
    if (node.kind != CaseNode::Kind::sequence) {
      type_error(node, expected);
    }
    std::vector<Element> values;
    values.reserve(node.items.size());
    for (std::size_t i = 0; i < node.items.size(); ++i) {
      values.push_back(element(i).read<Element>(*node.items[i], range));
    }
    return values;
  }

  template <class Number>
  static bool parse_number(const CaseNode& node, Number& value) {
    if (node.kind != CaseNode::Kind::scalar) {
      return false;
    }
    const std::string& text = node.text;
    const char* first = text.data();
    const char* last = text.data() + text.size();
    if (first != last && *first == '+') {
      ++first;  // YAML allows "+2.5"; from_chars does not
      if (first != last && (*first == '+' || *first == '-')) {
        return false;
      }
    }
    const auto result = std::from_chars(first, last, value);
    return result.ec == std::errc() && result.ptr == last;
  }

  void check_range(const CaseNode& node, double value, Range range) const {
    if (!range.contains(value)) {
      fail(location(m_file, node.origin), m_path,
           "value " + node.text + " is out of range; expected " + range.describe());
    }
  }

  void require_no_range(Range range) const {
    // A programming error in the reading component, not a user error.
    if (!range.is_none()) {
      throw std::logic_error(m_path + ": a Range applies to numbers only");
    }
  }

  const std::string& m_file;
  std::string m_path;
};

}  // namespace

// ---------------------------------------------------------------------------
// Range

Range Range::none() {
  return Range(Kind::none, 0, 0);
}
Range Range::positive() {
  return Range(Kind::greater_than, 0, 0);
}
Range Range::non_negative() {
  return Range(Kind::at_least, 0, 0);
}
Range Range::at_least(double low) {
  return Range(Kind::at_least, low, 0);
}
Range Range::greater_than(double low) {
  return Range(Kind::greater_than, low, 0);
}

Range Range::between(double low, double high) {
  if (!(low <= high)) {
    throw std::logic_error("Range::between(" + format_number(low) + ", " + format_number(high) +
                           "): empty range");
  }
  return Range(Kind::between, low, high);
}

bool Range::contains(double x) const {
  switch (m_kind) {
    case Kind::none:
      return true;
    case Kind::at_least:
      return x >= m_low;
    case Kind::greater_than:
      return x > m_low;
    case Kind::between:
      return x >= m_low && x <= m_high;
  }
  return false;
}

std::string Range::describe() const {
  switch (m_kind) {
    case Kind::none:
      return "any value";
    case Kind::at_least:
      return ">= " + format_number(m_low);
    case Kind::greater_than:
      return "> " + format_number(m_low);
    case Kind::between:
      return ">= " + format_number(m_low) + " and <= " + format_number(m_high);
  }
  return "?";
}

// ---------------------------------------------------------------------------
// CaseSection

struct CaseSection::Impl {
  // The tree is shared so that a section may outlive the CaseDocument it came
  // from; `node` points into it and stays valid as long as `tree` does.
  std::shared_ptr<CaseTree> tree;
  CaseNode* node;
  std::string path;
  CaseOrigin origin;

  const std::string& file() const { return tree->file_name; }
  void declare(const std::string& key) const { node->declared.insert(key); }
  CaseNode::Entry* find(const std::string& key) const { return find_entry(*node, key); }
  ValueReader reader(const std::string& key) const {
    return ValueReader(file(), child_path(path, key));
  }

  [[noreturn]] void missing(const std::string& key) const {
    // A present key that looks like a misspelling of the missing one is the
    // likelier mistake: point at it rather than at the section.
    for (const CaseNode::Entry& entry : node->entries) {
      if (node->declared.count(entry.key) == 0 && closest_match(entry.key, {key})) {
        fail(location(file(), entry.key_origin), path,
             "unknown key '" + entry.key + "'; did you mean '" + key + "'? (required key '" + key +
                 "' is missing)");
      }
    }
    fail(location(file(), origin), path, "missing required key '" + key + "'");
  }

  CaseSection child(CaseNode& value, std::string child_path, CaseOrigin child_origin) const {
    return CaseSection::make(tree, &value, std::move(child_path), std::move(child_origin));
  }

  CaseSection mapping_of(CaseNode::Entry& entry) const {
    if (entry.value->kind != CaseNode::Kind::mapping) {
      const std::string hint = entry.value->kind == CaseNode::Kind::null
                                   ? "a mapping (write '" + entry.key + ": {}' for an empty one)"
                                   : "a mapping";
      reader(entry.key).type_error(*entry.value, hint);
    }
    return child(*entry.value, child_path(path, entry.key), entry_origin(entry));
  }

  std::vector<CaseSection> list_of(CaseNode::Entry& entry) const {
    const CaseNode& list = *entry.value;
    const std::string list_path = child_path(path, entry.key);
    if (list.kind != CaseNode::Kind::sequence) {
      reader(entry.key).type_error(list, "a list of mappings");
    }
    std::vector<CaseSection> result;
    for (std::size_t i = 0; i < list.items.size(); ++i) {
      CaseNode& item = *list.items[i];
      const std::string item_path = list_path + "[" + std::to_string(i) + "]";
      if (item.kind != CaseNode::Kind::mapping) {
        ValueReader(file(), item_path).type_error(item, "a mapping");
      }
      result.push_back(child(item, item_path, item.origin));
    }
    return result;
  }

  std::string check_choice(const std::string& key, const CaseNode& value,
                           const std::vector<std::string>& valid) const {
    const ValueReader values = reader(key);
    std::string name = values.read_string(value);
    for (const std::string& candidate : valid) {
      if (candidate == name) {
        return name;
      }
    }
    fail(location(file(), value.origin), child_path(path, key),
         "unknown " + key + " '" + name + "'" + did_you_mean(name, valid, "valid"));
  }
};

CaseSection::CaseSection(std::shared_ptr<const Impl> impl) : m_impl(std::move(impl)) {}

CaseSection CaseSection::make(std::shared_ptr<CaseTree> tree, CaseNode* node, std::string path,
                              CaseOrigin origin) {
  auto impl = std::make_shared<Impl>();
  impl->tree = std::move(tree);
  impl->node = node;
  impl->path = std::move(path);
  impl->origin = std::move(origin);
  return CaseSection(std::move(impl));
}

template <CaseValue T>
T CaseSection::required(const std::string& key, Range range) const {
  m_impl->declare(key);
  CaseNode::Entry* entry = m_impl->find(key);
  if (entry == nullptr) {
    m_impl->missing(key);
  }
  return m_impl->reader(key).read<T>(*entry->value, range);
}

template <CaseValue T>
T CaseSection::optional(const std::string& key, const T& fallback, Range range) const {
  m_impl->declare(key);
  CaseNode::Entry* entry = m_impl->find(key);
  if (entry == nullptr) {
    return fallback;
  }
  return m_impl->reader(key).read<T>(*entry->value, range);
}

std::string CaseSection::choice(const std::string& key,
                                const std::vector<std::string>& valid) const {
  m_impl->declare(key);
  CaseNode::Entry* entry = m_impl->find(key);
  if (entry == nullptr) {
    m_impl->missing(key);
  }
  return m_impl->check_choice(key, *entry->value, valid);
}

std::string CaseSection::choice(const std::string& key, const std::vector<std::string>& valid,
                                const std::string& fallback) const {
  bool fallback_valid = false;
  for (const std::string& candidate : valid) {
    fallback_valid = fallback_valid || candidate == fallback;
  }
  if (!fallback_valid) {
    throw std::logic_error(child_path(path(), key) + ": default '" + fallback +
                           "' is not a valid choice");
  }
  m_impl->declare(key);
  CaseNode::Entry* entry = m_impl->find(key);
  if (entry == nullptr) {
    return fallback;
  }
  return m_impl->check_choice(key, *entry->value, valid);
}

bool CaseSection::has(const std::string& key) const {
  m_impl->declare(key);
  return m_impl->find(key) != nullptr;
}

CaseSection CaseSection::section(const std::string& key) const {
  m_impl->declare(key);
  CaseNode::Entry* entry = m_impl->find(key);
  if (entry == nullptr) {
    m_impl->missing(key);
  }
  return m_impl->mapping_of(*entry);
}

std::optional<CaseSection> CaseSection::optional_section(const std::string& key) const {
  m_impl->declare(key);
  CaseNode::Entry* entry = m_impl->find(key);
  if (entry == nullptr) {
    return std::nullopt;
  }
  return m_impl->mapping_of(*entry);
}

std::vector<CaseSection> CaseSection::sections(const std::string& key) const {
  m_impl->declare(key);
  CaseNode::Entry* entry = m_impl->find(key);
  if (entry == nullptr) {
    m_impl->missing(key);
  }
  return m_impl->list_of(*entry);
}

std::vector<CaseSection> CaseSection::optional_sections(const std::string& key) const {
  m_impl->declare(key);
  CaseNode::Entry* entry = m_impl->find(key);
  if (entry == nullptr) {
    return {};
  }
  return m_impl->list_of(*entry);
}

std::vector<std::string> CaseSection::keys() const {
  std::vector<std::string> result;
  result.reserve(m_impl->node->entries.size());
  for (const CaseNode::Entry& entry : m_impl->node->entries) {
    result.push_back(entry.key);
  }
  return result;
}

std::string CaseSection::where(const std::string& key) const {
  if (!key.empty()) {
    if (CaseNode::Entry* entry = m_impl->find(key)) {
      return location(m_impl->file(), entry_origin(*entry));
    }
  }
  return location(m_impl->file(), m_impl->origin);
}

std::string CaseSection::path() const {
  return m_impl->path;
}

std::string CaseSection::file() const {
  return m_impl->file();
}

void CaseSection::finish() const {
  const std::set<std::string>& declared = m_impl->node->declared;
  for (const CaseNode::Entry& entry : m_impl->node->entries) {
    if (declared.contains(entry.key)) {
      continue;
    }
    const std::vector<std::string> valid(declared.begin(), declared.end());
    const std::string hint = valid.empty() ? "; this section takes no keys"
                                           : did_you_mean(entry.key, valid, "valid keys");
    fail(location(m_impl->file(), entry_origin(entry)), m_impl->path,
         "unknown key '" + entry.key + "'" + hint);
  }
}

// Explicit instantiations for every CaseValue type (the header has no definitions).
template double CaseSection::required<double>(const std::string&, Range) const;
template int CaseSection::required<int>(const std::string&, Range) const;
template bool CaseSection::required<bool>(const std::string&, Range) const;
template std::string CaseSection::required<std::string>(const std::string&, Range) const;
template Vec3 CaseSection::required<Vec3>(const std::string&, Range) const;
template std::vector<double> CaseSection::required<std::vector<double>>(const std::string&,
                                                                        Range) const;
template std::vector<int> CaseSection::required<std::vector<int>>(const std::string&, Range) const;
template std::vector<std::string> CaseSection::required<std::vector<std::string>>(
    const std::string&, Range) const;

template double CaseSection::optional<double>(const std::string&, const double&, Range) const;
template int CaseSection::optional<int>(const std::string&, const int&, Range) const;
template bool CaseSection::optional<bool>(const std::string&, const bool&, Range) const;
template std::string CaseSection::optional<std::string>(const std::string&, const std::string&,
                                                        Range) const;
template Vec3 CaseSection::optional<Vec3>(const std::string&, const Vec3&, Range) const;
template std::vector<double> CaseSection::optional<std::vector<double>>(const std::string&,
                                                                        const std::vector<double>&,
                                                                        Range) const;
template std::vector<int> CaseSection::optional<std::vector<int>>(const std::string&,
                                                                  const std::vector<int>&,
                                                                  Range) const;
template std::vector<std::string> CaseSection::optional<std::vector<std::string>>(
    const std::string&, const std::vector<std::string>&, Range) const;

}  // namespace oversea
