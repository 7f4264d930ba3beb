#pragma once
// Loading a YAML case file, applying `--set key.path=value` overrides, and
// writing back the effective case (DESIGN.md, "Case file" and "Command line").
//
// Includes: a top-level `include: file.yaml` (or a list of files, relative to
// the including file) gives defaults: every key of the included file that the
// case does not set itself is added, mappings merged key by key, lists taken
// whole. Overrides apply after the merge, so `--set` reaches included keys,
// and messages name the included file and line for its values.
//
// Overrides: `path=value`, path segments separated by '.'. On a mapping a
// segment is a key (missing intermediate mappings are created); on a list a
// number is an index (`grids.0.generator.n=32`) and a name selects the element
// whose `name:` equals it (`grids.sphere.generator.n=32`). The value is parsed
// as YAML, so `[0, 0, 1]`, `true`, `2.5` and `abc` all work. A misspelt key
// is caught later by CaseSection::finish(), whose message then names the
// `--set` it came from.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/CaseSection.hpp"

namespace oversea {

/// A parsed case: the tree every CaseSection views. Cheap to copy; copies
/// share the tree (including which keys have been read).
class CaseDocument {
 public:
  /// Reads and parses `file`, then applies `overrides` in order. Throws
  /// InputError if the file cannot be read, is not valid YAML, is not a
  /// mapping, repeats a key within one mapping, or an override is invalid.
  static CaseDocument load(const std::filesystem::path& file,
                           const std::vector<std::string>& overrides = {});

  /// Like load(), from `text`; `file_name` is used in messages (tests, the
  /// built-in demo case).
  static CaseDocument parse(const std::string& text, const std::string& file_name,
                            const std::vector<std::string>& overrides = {});

  /// The top-level mapping.
  CaseSection root() const;

  /// The effective case after overrides as YAML text, keys in file order
  /// (comments and anchors are not kept); parse(dump()) reads the same values.
  std::string dump() const;

 private:
  explicit CaseDocument(std::shared_ptr<detail::CaseTree> tree) : m_tree(std::move(tree)) {}
  std::shared_ptr<detail::CaseTree> m_tree;
};

}  // namespace oversea
