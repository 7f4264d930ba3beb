#pragma once
// The output directory of a run (DESIGN.md, "Outputs"): summary.json, log.txt,
// case.yaml (the effective case after --set), vtk/. Every file in it is written
// atomically.

#include <filesystem>
#include <string>

#include "core/Json.hpp"

namespace oversea {

/// Paths inside one run's output directory; creates the directories.
class OutputDirectory {
 public:
  /// Creates `root` and `root/vtk` (rank 0 only; others just remember paths).
  /// Throws InputError naming the path if it cannot be created.
  OutputDirectory(std::filesystem::path root, bool create);

  const std::filesystem::path& root() const { return m_root; }
  std::filesystem::path vtk() const { return m_root / "vtk"; }
  std::filesystem::path summary() const { return m_root / "summary.json"; }
  std::filesystem::path log() const { return m_root / "log.txt"; }
  std::filesystem::path effective_case() const { return m_root / "case.yaml"; }
  std::filesystem::path checkpoint() const { return m_root / "checkpoint"; }

  /// Writes summary.json atomically.
  void write_summary(const Json& summary) const;

 private:
  std::filesystem::path m_root;
};

}  // namespace oversea
