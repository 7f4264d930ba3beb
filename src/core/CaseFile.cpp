#include "core/CaseFile.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "core/ClosestMatch.hpp"
#include "core/Error.hpp"

namespace oversea {

using detail::CaseNode;
using detail::CaseOrigin;
using detail::CaseTree;

namespace {

// Limits on the converted tree. yaml-cpp shares aliased nodes, the copy below
// does not: a recursive alias or an alias "bomb" would otherwise never end.
constexpr int max_depth = 200;
constexpr std::size_t max_nodes = 1'000'000;

std::string position(const YAML::Mark& mark) {
  return std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::string with_position(const std::string& file, const YAML::Mark& mark) {
  return mark.is_null() ? file : file + ":" + position(mark);
}

/// "file:line:col" of a converted node (the included file's name for its nodes).
std::string location_of(const std::string& file, const CaseOrigin& origin) {
  return (origin.file.empty() ? file : origin.file) + ":" + std::to_string(origin.line) + ":" +
         std::to_string(origin.column);
}

std::string kind_name(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Null:
      return "an empty value";
    default:
      return "'" + node.Scalar() + "'";
  }
}

/// Converts a yaml-cpp tree into CaseNodes, rejecting duplicate and non-scalar
/// keys. For an override value every node gets the override as its origin.
class Converter {
 public:
  /// `included`: the nodes come from a file the case includes, and their
  /// origins name it.
  Converter(std::string file, std::string override_text, bool included = false)
      : m_file(std::move(file)), m_override(std::move(override_text)), m_included(included) {}

  void convert(const YAML::Node& from, CaseNode& to, const std::string& path, int depth) {
    if (depth > max_depth || ++m_n_nodes > max_nodes) {
      // No path: under a recursive alias it would be hundreds of "[0]".
      fail(from.Mark(), "", "the case nests too deep or is too large (a recursive alias?)");
    }
    to.origin = origin(from.Mark());
    switch (from.Type()) {
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined:
        to.kind = CaseNode::Kind::null;
        break;
      case YAML::NodeType::Scalar:
        to.kind = CaseNode::Kind::scalar;
        to.text = from.Scalar();
        // yaml-cpp tags plain scalars "?"; quoted ones "!", explicit tags their name.
        to.quoted = from.Tag() != "?";
        break;
      case YAML::NodeType::Sequence: {
        to.kind = CaseNode::Kind::sequence;
        std::size_t i = 0;
        for (const auto& item : from) {
          auto child = std::make_unique<CaseNode>();
          convert(item, *child, path + "[" + std::to_string(i++) + "]", depth + 1);
          to.items.push_back(std::move(child));
        }
        break;
      }
      case YAML::NodeType::Map:
        to.kind = CaseNode::Kind::mapping;
        convert_mapping(from, to, path, depth);
        break;
    }
  }

 private:
  void convert_mapping(const YAML::Node& from, CaseNode& to, const std::string& path, int depth) {
    // yaml-cpp keeps the last of two equal keys without a word; a typo'd
    // copy-paste would silently change a case, so duplicates are errors.
    std::unordered_map<std::string, YAML::Mark> seen;
    for (auto it = from.begin(); it != from.end(); ++it) {
      // By value: yaml-cpp's iterator hands out a temporary pair.
      const YAML::Node key = it->first;
      const YAML::Node value = it->second;
      if (!key.IsScalar()) {
        fail(key.Mark(), path, "a key must be a name, got " + kind_name(key));
      }
      const std::string& name = key.Scalar();
      const auto [previous, inserted] = seen.emplace(name, key.Mark());
      if (!inserted) {
        fail(key.Mark(), path,
             "duplicate key '" + name + "' (first given at line " +
                 std::to_string(previous->second.line + 1) + ")");
      }
      CaseNode::Entry entry{name, origin(key.Mark()), std::make_unique<CaseNode>()};
      convert(value, *entry.value, path.empty() ? name : path + "." + name, depth + 1);
      // An empty value (`radius:`) is marked at the start of the next line;
      // its key is where a user looks.
      if (entry.value->kind == CaseNode::Kind::null) {
        entry.value->origin = entry.key_origin;
      }
      to.entries.push_back(std::move(entry));
    }
  }

  CaseOrigin origin(const YAML::Mark& mark) const {
    if (!m_override.empty()) {
      return CaseOrigin{0, 0, m_override, {}};
    }
    if (mark.is_null()) {
      return CaseOrigin{};
    }
    return CaseOrigin{mark.line + 1, mark.column + 1, "", m_included ? m_file : std::string()};
  }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& path,
                         const std::string& what) const {
    const std::string where =
        m_override.empty() ? with_position(m_file, mark) : "--set " + m_override;
    throw InputError(where + ": " + (path.empty() ? std::string() : path + ": ") + what);
  }

  std::string m_file;
  std::string m_override;
  bool m_included = false;
  std::size_t m_n_nodes = 0;
};

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) {
    return "";
  }
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

bool is_index(const std::string& segment) {
  if (segment.empty()) {
    return false;
  }
  for (char c : segment) {
    if (c < '0' || c > '9') {
      return false;
    }
  }
  return true;
}

/// The `name:` of a list element, if it is a mapping with a scalar name.
const std::string* element_name(const CaseNode& element) {
  if (element.kind != CaseNode::Kind::mapping) {
    return nullptr;
  }
  for (const CaseNode::Entry& entry : element.entries) {
    if (entry.key == "name" && entry.value->kind == CaseNode::Kind::scalar) {
      return &entry.value->text;
    }
  }
  return nullptr;
}

/// Applies one `--set path=value` to `root`.
class Override {
 public:
  explicit Override(const std::string& text) : m_text(trim(text)) {
    const auto equals = m_text.find('=');
    if (equals == std::string::npos || trim(m_text.substr(0, equals)).empty()) {
      fail("expected key.path=value");
    }
    const std::string path = trim(m_text.substr(0, equals));
    std::size_t start = 0;
    while (true) {
      const auto dot = path.find('.', start);
      m_segments.push_back(trim(path.substr(start, dot - start)));
      if (m_segments.back().empty()) {
        fail("empty key in '" + path + "'");
      }
      if (dot == std::string::npos) {
        break;
      }
      start = dot + 1;
    }
    m_value_text = trim(m_text.substr(equals + 1));
  }

  void apply(CaseNode& root) const {
    CaseNode* node = &root;
    for (std::size_t i = 0; i < m_segments.size(); ++i) {
      const bool last = i + 1 == m_segments.size();
      std::unique_ptr<CaseNode>& slot = child_slot(*node, i);
      if (last) {
        slot = parse_value();
      } else if (!slot) {
        // A missing intermediate mapping: create it, owned by this override.
        slot = std::make_unique<CaseNode>();
        slot->kind = CaseNode::Kind::mapping;
        slot->origin = CaseOrigin{0, 0, m_text, {}};
      }
      node = slot.get();
    }
  }

 private:
  /// The slot in `node` that segment i names; an empty slot for a new key.
  std::unique_ptr<CaseNode>& child_slot(CaseNode& node, std::size_t i) const {
    const std::string& segment = m_segments[i];
    if (node.kind == CaseNode::Kind::null) {
      // `solver:` left empty in the file: setting a key inside makes it a mapping.
      node.kind = CaseNode::Kind::mapping;
    }
    if (node.kind == CaseNode::Kind::mapping) {
      for (CaseNode::Entry& entry : node.entries) {
        if (entry.key == segment) {
          return entry.value;
        }
      }
      node.entries.push_back(CaseNode::Entry{segment, CaseOrigin{0, 0, m_text, {}}, nullptr});
      return node.entries.back().value;
    }
    if (node.kind == CaseNode::Kind::sequence) {
      if (is_index(segment)) {
        // Compare as text length first so a huge index cannot overflow.
        const std::size_t n = node.items.size();
        if (segment.size() > 9 || std::stoul(segment) >= n) {
          fail("index " + segment + " is out of range; '" + prefix(i) + "' has " +
               std::to_string(n) + (n == 1 ? " element" : " elements"));
        }
        return node.items[std::stoul(segment)];
      }
      return element_by_name(node, i);
    }
    fail("'" + prefix(i) + "' is a value ('" + node.text + "'), not a mapping or a list");
  }

  std::unique_ptr<CaseNode>& element_by_name(CaseNode& list, std::size_t i) const {
    const std::string& segment = m_segments[i];
    std::vector<std::string> names;
    std::unique_ptr<CaseNode>* found = nullptr;
    for (std::unique_ptr<CaseNode>& element : list.items) {
      const std::string* name = element_name(*element);
      if (name == nullptr) {
        continue;
      }
      if (*name == segment) {
        if (found != nullptr) {
          fail("several elements of '" + prefix(i) + "' have name '" + segment + "'; use an index");
        }
        found = &element;
      }
      names.push_back(*name);
    }
    if (found == nullptr) {
      if (list.items.empty()) {
        fail("'" + prefix(i) + "' is an empty list");
      }
      if (names.empty()) {
        fail("no element of '" + prefix(i) + "' has a name; use an index from 0 to " +
             std::to_string(list.items.size() - 1));
      }
      fail("no element of '" + prefix(i) + "' has name '" + segment + "'" +
           did_you_mean(segment, names, "available"));
    }
    return *found;
  }

  std::unique_ptr<CaseNode> parse_value() const {
    YAML::Node value;
    try {
      value = YAML::Load(m_value_text);
    } catch (const YAML::Exception& e) {
      fail("malformed value: " + e.msg);
    }
    auto node = std::make_unique<CaseNode>();
    Converter(std::string(), m_text).convert(value, *node, "", 0);
    return node;
  }

  /// The path up to segment i (excluded), as the user wrote it.
  std::string prefix(std::size_t i) const {
    std::string joined;
    for (std::size_t k = 0; k < i; ++k) {
      joined += (k == 0 ? "" : ".") + m_segments[k];
    }
    return joined;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("--set '" + m_text + "': " + what);
  }

  std::string m_text;
  std::vector<std::string> m_segments;
  std::string m_value_text;
};

void emit(YAML::Emitter& out, const CaseNode& node) {
  switch (node.kind) {
    case CaseNode::Kind::null:
      out << YAML::Null;
      break;
    case CaseNode::Kind::scalar:
      if (node.quoted) {
        out << YAML::DoubleQuoted;
      }
      out << node.text;
      break;
    case CaseNode::Kind::sequence: {
      // Short lists of numbers (origins, axes) read best on one line.
      bool all_scalars = !node.items.empty();
      for (const auto& item : node.items) {
        all_scalars = all_scalars && item->kind != CaseNode::Kind::mapping &&
                      item->kind != CaseNode::Kind::sequence;
      }
      if (all_scalars) {
        out << YAML::Flow;
      }
      out << YAML::BeginSeq;
      for (const auto& item : node.items) {
        emit(out, *item);
      }
      out << YAML::EndSeq;
      break;
    }
    case CaseNode::Kind::mapping:
      out << YAML::BeginMap;
      for (const CaseNode::Entry& entry : node.entries) {
        out << YAML::Key << entry.key << YAML::Value;
        emit(out, *entry.value);
      }
      out << YAML::EndMap;
      break;
  }
}

}  // namespace

namespace {

std::string read_case_text(const std::string& name, const std::string& what) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> stream(std::fopen(name.c_str(), "rb"),
                                                         &std::fclose);
  if (!stream) {
    throw InputError("cannot read " + what + " '" + name + "': " + std::strerror(errno));
  }
  std::string text;
  char buffer[1 << 16];
  std::size_t n_read = 0;
  while ((n_read = std::fread(buffer, 1, sizeof buffer, stream.get())) > 0) {
    text.append(buffer, n_read);
  }
  // fopen succeeds on a directory; the read then fails with EISDIR.
  if (std::ferror(stream.get())) {
    throw InputError("cannot read " + what + " '" + name + "': " + std::strerror(errno));
  }
  return text;
}

/// The one YAML mapping of `text` converted into `to`.
void convert_document(const std::string& text, const std::string& file_name, bool included,
                      CaseNode& to) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw InputError(with_position(file_name, e.mark) + ": malformed YAML: " + e.msg);
  }
  if (documents.empty()) {
    throw InputError(file_name + ": the case file is empty; expected a mapping of keys");
  }
  if (documents.size() > 1) {
    throw InputError(with_position(file_name, documents[1].Mark()) + ": the case file holds " +
                     std::to_string(documents.size()) + " YAML documents; expected one");
  }
  const YAML::Node& root = documents.front();
  if (!root.IsMap()) {
    throw InputError(with_position(file_name, root.Mark()) +
                     ": expected a mapping of keys at the top of the case, got " + kind_name(root));
  }
  Converter(file_name, "", included).convert(root, to, "", 0);
}

/// Adds to mapping `to` every key of mapping `from` it lacks; where both hold
/// a mapping under one key, merges them the same way. The case's own values
/// win: an included file gives defaults.
void merge_defaults(CaseNode& to, CaseNode& from) {
  for (CaseNode::Entry& entry : from.entries) {
    auto it = std::find_if(to.entries.begin(), to.entries.end(),
                           [&](const CaseNode::Entry& e) { return e.key == entry.key; });
    if (it == to.entries.end()) {
      to.entries.push_back(std::move(entry));
    } else if (it->value->kind == CaseNode::Kind::mapping &&
               entry.value->kind == CaseNode::Kind::mapping) {
      merge_defaults(*it->value, *entry.value);
    }
  }
}

/// Replaces the top-level `include:` (a file name or a list of them, relative
/// to the including file) by the keys of those files that the case does not
/// set itself. Included files may include others; a cycle is an error.
void resolve_includes(CaseNode& root, const std::string& file_name,
                      std::vector<std::filesystem::path>& chain) {
  auto it = std::find_if(root.entries.begin(), root.entries.end(),
                         [](const CaseNode::Entry& e) { return e.key == "include"; });
  if (it == root.entries.end()) {
    return;
  }
  CaseNode::Entry entry = std::move(*it);
  root.entries.erase(it);
  const std::string where = location_of(file_name, entry.key_origin);
  std::vector<const CaseNode*> names;
  if (entry.value->kind == CaseNode::Kind::scalar) {
    names.push_back(entry.value.get());
  } else if (entry.value->kind == CaseNode::Kind::sequence) {
    for (const auto& item : entry.value->items) {
      names.push_back(item.get());
    }
  }
  if (names.empty()) {
    throw InputError(where + ": include: expected a file name or a list of file names");
  }
  const std::filesystem::path directory = std::filesystem::path(file_name).parent_path();
  for (const CaseNode* name : names) {
    if (name->kind != CaseNode::Kind::scalar || name->text.empty()) {
      throw InputError(where + ": include: expected a file name, got a " +
                       (name->kind == CaseNode::Kind::mapping ? "mapping" : "list or empty value"));
    }
    const std::filesystem::path path = directory / name->text;
    std::error_code ec;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, ec);
    if (std::find(chain.begin(), chain.end(), canonical) != chain.end()) {
      throw InputError(where + ": include: '" + path.string() +
                       "' includes itself (directly or through another file)");
    }
    if (!std::filesystem::is_regular_file(path)) {
      throw InputError(where + ": include: no file '" + path.string() +
                       "' (names are relative to the including file)");
    }
    CaseNode included;
    convert_document(read_case_text(path.string(), "included case file"), path.string(), true,
                     included);
    chain.push_back(canonical);
    resolve_includes(included, path.string(), chain);
    chain.pop_back();
    merge_defaults(root, included);
  }
}

}  // namespace

CaseDocument CaseDocument::load(const std::filesystem::path& file,
                                const std::vector<std::string>& overrides) {
  const std::string name = file.string();
  return parse(read_case_text(name, "case file"), name, overrides);
}

CaseDocument CaseDocument::parse(const std::string& text, const std::string& file_name,
                                 const std::vector<std::string>& overrides) {
  auto tree = std::make_shared<CaseTree>();
  tree->file_name = file_name;
  convert_document(text, file_name, false, tree->root);
  std::error_code ec;
  std::vector<std::filesystem::path> chain = {std::filesystem::weakly_canonical(file_name, ec)};
  resolve_includes(tree->root, file_name, chain);
  for (const std::string& text_of_override : overrides) {
    Override(text_of_override).apply(tree->root);
  }
  return CaseDocument(std::move(tree));
}

CaseSection CaseDocument::root() const {
  return CaseSection::make(m_tree, &m_tree->root, "", m_tree->root.origin);
}

std::string CaseDocument::dump() const {
  YAML::Emitter out;
  emit(out, m_tree->root);
  if (!out.good()) {
    throw std::logic_error("CaseDocument::dump: " + out.GetLastError());
  }
  return std::string(out.c_str()) + "\n";
}

}  // namespace oversea
