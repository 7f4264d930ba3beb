#include "core/Log.hpp"

#include <cstring>
#include <ostream>

#include "core/Error.hpp"

namespace oversea {

Log::Log(std::ostream& console, bool active) : m_console(console), m_active(active) {}

void Log::open_file(const std::filesystem::path& file) {
  if (!m_active)
    return;
  m_file.open(file, std::ios::out | std::ios::trunc);
  if (!m_file) {
    throw InputError("cannot write log file '" + file.string() + "': " + std::strerror(errno));
  }
}

void Log::info(const std::string& line) {
  write(line);
}

void Log::warn(const std::string& line) {
  write("warning: " + line);
}

void Log::write(const std::string& line) {
  if (!m_active)
    return;
  m_console << line << '\n' << std::flush;
  if (m_file.is_open())
    m_file << line << '\n' << std::flush;
}

}  // namespace oversea
