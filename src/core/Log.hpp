#pragma once
// What a run prints: to the console and, once the output directory is known,
// to log.txt. Only rank 0 writes, so messages appear once under MPI. Each line
// is flushed, so a killed run leaves a log that ends where it stopped.

#include <filesystem>
#include <fstream>
#include <iosfwd>
#include <string>

namespace oversea {

/// A line-oriented log owned by one run; passed by reference, never global.
class Log {
 public:
  /// Logs to `console` (and nowhere else until open_file); silent when `active` is false.
  explicit Log(std::ostream& console, bool active = true);
  /// Also writes every following line to `file` (truncated first).
  void open_file(const std::filesystem::path& file);
  /// An informational line.
  void info(const std::string& line);
  /// A warning line, prefixed "warning: ".
  void warn(const std::string& line);

 private:
  std::ostream& m_console;
  std::ofstream m_file;
  bool m_active;
  void write(const std::string& line);
};

}  // namespace oversea
