#include "sim/OutputDirectory.hpp"

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"

namespace oversea {

OutputDirectory::OutputDirectory(std::filesystem::path root, bool create)
    : m_root(std::move(root)) {
  if (!create)
    return;
  std::error_code ec;
  std::filesystem::create_directories(vtk(), ec);
  if (ec) {
    throw InputError("cannot create output directory '" + vtk().string() + "': " + ec.message());
  }
}

void OutputDirectory::write_summary(const Json& summary) const {
  write_file_atomically(this->summary(), summary.dump(2));
}

}  // namespace oversea
