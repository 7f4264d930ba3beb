#pragma once
// Typed, validated reading of one mapping of a case file (DESIGN.md, "Case
// file"). Each component reads its own section into a small options struct:
//
//   GeneratorOptions read_options(const CaseSection& s) {
//     GeneratorOptions o;
//     o.radius = s.required<double>("radius", Range::positive());
//     o.n_radial = s.optional<int>("n_radial", 16, Range::at_least(2));
//     s.finish();  // any other key present in the file is a typo: error
//     return o;
//   }
//
// Every error is an InputError whose message starts with "file:line:col: " (or
// "--set path=value: " for a value given on the command line) followed by the
// key path, e.g. "case.yaml:14:16: grids[0].generator.radius: value -0.5 is
// out of range; expected > 0". Key paths name sequence elements by index
// (`grids[0].generator`), the same index a `--set grids.0...` override uses.
//
// yaml-cpp stays out of this header: the document is converted once into the
// small tree below, which keeps positions, override origins and key order.

#include <concepts>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace oversea {

class CaseDocument;

namespace detail {

/// Where a case node came from: a 1-based position in the case file, or the
/// `--set` override that created or replaced it (then `override_text` is set).
struct CaseOrigin {
  int line = 0;
  int column = 0;
  std::string override_text;
  /// The file the node was read from when it is not the case file itself
  /// (a file the case includes); empty for the case file.
  std::string file;
};

/// One node of a parsed case. Internal to src/core: CaseDocument builds the
/// tree, CaseSection reads it; nothing else should touch it.
struct CaseNode {
  enum class Kind { null, scalar, sequence, mapping };
  /// One `key: value` pair of a mapping.
  struct Entry {
    std::string key;
    CaseOrigin key_origin;
    std::unique_ptr<CaseNode> value;
  };

  Kind kind = Kind::null;
  /// Scalar text as written (after YAML unquoting).
  std::string text;
  /// True for quoted or explicitly tagged scalars, so dump() keeps `"123"` a string.
  bool quoted = false;
  CaseOrigin origin;
  std::vector<std::unique_ptr<CaseNode>> items;
  /// Mapping entries in file order (overrides append new keys at the end).
  std::vector<Entry> entries;
  /// Keys of this mapping asked for by any CaseSection viewing it; finish()
  /// rejects the others. Kept in the node so every view of a mapping agrees.
  std::set<std::string> declared;
};

/// A whole parsed case: the file name used in messages and the root mapping.
struct CaseTree {
  std::string file_name;
  CaseNode root;
};

}  // namespace detail

/// Admissible interval of a numeric case value, checked on int and double
/// values (and on every element of a numeric list).
struct Range {
  /// Any value.
  static Range none();
  /// x > 0.
  static Range positive();
  /// x >= 0.
  static Range non_negative();
  /// x >= low.
  static Range at_least(double low);
  /// x > low.
  static Range greater_than(double low);
  /// low <= x <= high (inclusive); requires low <= high.
  static Range between(double low, double high);

  /// Whether `x` lies in the range.
  bool contains(double x) const;
  /// Whether this is Range::none().
  bool is_none() const { return m_kind == Kind::none; }
  /// The condition in words for messages, e.g. "> 0" or ">= 0 and <= 1".
  std::string describe() const;

 private:
  enum class Kind { none, at_least, greater_than, between };
  Range(Kind kind, double low, double high) : m_kind(kind), m_low(low), m_high(high) {}
  Kind m_kind;
  double m_low;
  double m_high;
};

/// Types a case value can be read as. Vec3 is a YAML list of exactly three
/// numbers; the vectors are YAML lists of any length (including `[]`).
template <class T>
concept CaseValue = std::same_as<T, double> || std::same_as<T, int> || std::same_as<T, bool> ||
    std::same_as<T, std::string> || std::same_as<T, Vec3> || std::same_as<T, std::vector<double>> ||
    std::same_as<T, std::vector<int>> || std::same_as<T, std::vector<std::string>>;

/// A view on one YAML mapping inside a case document, with the file name and
/// its key path. Cheap to copy; copies and the document share the parsed tree,
/// which stays alive as long as any view on it does. Not thread-safe: reading
/// records which keys were declared.
class CaseSection {
 public:
  /// Value of `key`, which must be present; numbers are checked against `range`.
  template <CaseValue T>
  T required(const std::string& key, Range range = Range::none()) const;

  /// Value of `key`, or `fallback` if the key is absent. A key that is present
  /// but empty (`key:` with no value) is a type error, not the fallback.
  template <CaseValue T>
  T optional(const std::string& key, const T& fallback, Range range = Range::none()) const;

  /// Value of the required string `key`, which must be one of `valid`; the
  /// error lists `valid` (in the given order) and the closest name.
  std::string choice(const std::string& key, const std::vector<std::string>& valid) const;

  /// Like choice(), but returns `fallback` (which must be in `valid`) if `key` is absent.
  std::string choice(const std::string& key, const std::vector<std::string>& valid,
                     const std::string& fallback) const;

  /// Whether `key` is present (also when its value is empty). Declares `key`.
  bool has(const std::string& key) const;

  /// The required mapping under `key`. An empty section must be written `key: {}`.
  CaseSection section(const std::string& key) const;

  /// The mapping under `key`, or nullopt if `key` is absent.
  std::optional<CaseSection> optional_section(const std::string& key) const;

  /// The required list of mappings under `key`; element i has path `path.key[i]`.
  std::vector<CaseSection> sections(const std::string& key) const;

  /// Like sections(), but an absent `key` gives an empty list.
  std::vector<CaseSection> optional_sections(const std::string& key) const;

  /// Keys present in this mapping, in file order (overrides last). Does not
  /// declare them: read each one (e.g. with section()) to accept it.
  std::vector<std::string> keys() const;

  /// "file:line:col" (1-based) of `key`, or of this section if `key` is empty
  /// or absent; "--set path=value" for a key or section given by an override.
  std::string where(const std::string& key = "") const;

  /// Key path of this section, e.g. "grids[1].generator"; empty for the root.
  std::string path() const;

  /// Name of the case file, as given to CaseDocument.
  std::string file() const;

  /// Throws InputError for the first key present in this mapping that no
  /// reading call declared, naming the closest declared key and all of them.
  /// Call it after reading every key of the section.
  void finish() const;

 private:
  friend class CaseDocument;
  struct Impl;
  explicit CaseSection(std::shared_ptr<const Impl> impl);
  /// View on `node`, a mapping inside `tree`.
  static CaseSection make(std::shared_ptr<detail::CaseTree> tree, detail::CaseNode* node,
                          std::string path, detail::CaseOrigin origin);

  std::shared_ptr<const Impl> m_impl;
};

}  // namespace oversea
