// Atomic output files: a killed writer, a throwing writer or a missing
// directory must leave the previous file exactly as it was.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"

namespace fs = std::filesystem;
using namespace oversea;

namespace {

// A fresh directory per test, removed with everything in it.
class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "oversea-atomic-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    m_dir = pattern;
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(m_dir, ignored);
  }
  fs::path m_dir;
};

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void write_plain(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_F(AtomicFileTest, CommitReplacesContent) {
  const fs::path target = m_dir / "history.csv";
  write_plain(target, "old\n");
  {
    AtomicFile file(target);
    file << "time,x\n" << 0.5 << "," << 2 << "\n";
    // Until commit the target is untouched and the new bytes go elsewhere.
    EXPECT_EQ(read_all(target), "old\n");
    EXPECT_EQ(file.temporary().parent_path(), target.parent_path());
    file.commit();
  }
  EXPECT_EQ(read_all(target), "time,x\n0.5,2\n");
  EXPECT_EQ(names_in(m_dir), std::vector<std::string>{"history.csv"});
}

TEST_F(AtomicFileTest, DestructionWithoutCommitKeepsOldContentAndRemovesTemporary) {
  const fs::path target = m_dir / "summary.json";
  write_plain(target, "{\"status\": \"old\"}");
  fs::path temporary;
  {
    AtomicFile file(target);
    file << "{\"status\": \"new";
    file.flush();
    temporary = file.temporary();
    EXPECT_TRUE(fs::exists(temporary));
  }
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_EQ(read_all(target), "{\"status\": \"old\"}");
  EXPECT_EQ(names_in(m_dir), std::vector<std::string>{"summary.json"});
}

TEST_F(AtomicFileTest, WriteFileAtomicallyCreatesAndReplaces) {
  const fs::path target = m_dir / "log.txt";
  write_file_atomically(target, "first");
  EXPECT_EQ(read_all(target), "first");
  // Larger than the stream's internal buffer, with embedded zero bytes.
  std::string big(300000, 'a');
  big[1000] = '\0';
  write_file_atomically(target, big);
  EXPECT_EQ(read_all(target), big);
  EXPECT_EQ(names_in(m_dir), std::vector<std::string>{"log.txt"});
}

TEST_F(AtomicFileTest, ReplaceFileAtomicallyRenamesWhatTheWriterWrote) {
  const fs::path target = m_dir / "grid.vtu";
  write_plain(target, "old");
  fs::path seen;
  replace_file_atomically(target, [&](const fs::path& temporary) {
    seen = temporary;
    EXPECT_EQ(temporary.parent_path(), target.parent_path());
    EXPECT_EQ(temporary.extension(), ".vtu");  // libraries may pick formats by extension
    write_plain(temporary, "new");
  });
  EXPECT_EQ(read_all(target), "new");
  EXPECT_FALSE(fs::exists(seen));
  EXPECT_EQ(names_in(m_dir), std::vector<std::string>{"grid.vtu"});
}

TEST_F(AtomicFileTest, ExceptionInWriterLeavesOldContentAndNoTemporary) {
  const fs::path target = m_dir / "grid.vtu";
  write_plain(target, "old content");
  EXPECT_THROW(replace_file_atomically(target,
                                       [&](const fs::path& temporary) {
                                         write_plain(temporary, "half of the new con");
                                         throw std::runtime_error("writer failed");
                                       }),
               std::runtime_error);
  EXPECT_EQ(read_all(target), "old content");
  EXPECT_EQ(names_in(m_dir), std::vector<std::string>{"grid.vtu"});
}

TEST_F(AtomicFileTest, MissingDirectoryNamesThePathAndTheReason) {
  const fs::path target = m_dir / "no-such-dir" / "out.pvd";
  for (int variant = 0; variant < 3; ++variant) {
    try {
      if (variant == 0)
        write_file_atomically(target, "x");
      if (variant == 1)
        AtomicFile file(target);
      if (variant == 2)
        replace_file_atomically(target, [](const fs::path&) {});
      ADD_FAILURE() << "variant " << variant << " did not throw";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(target.string()), std::string::npos) << message;
      EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
    }
  }
}

TEST_F(AtomicFileTest, ReadOnlyDirectoryNamesThePathAndTheReason) {
  const fs::path locked = m_dir / "locked";
  fs::create_directory(locked);
  write_plain(locked / "a.txt", "old");
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read |
                              fs::perms::others_exec);
  fs::permissions(m_dir, fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
  // Root ignores permissions (CI runs as root), so try as "nobody" in a child.
  std::fflush(nullptr);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0) << "fork failed";
  if (child == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0))
      ::_exit(2);
    try {
      write_file_atomically(locked / "a.txt", "new");
    } catch (const InputError& e) {
      const std::string message = e.what();
      const bool names_path = message.find((locked / "a.txt").string()) != std::string::npos;
      const bool names_reason = message.find("Permission denied") != std::string::npos;
      ::_exit(names_path && names_reason ? 0 : 3);
    } catch (...) {
      ::_exit(4);
    }
    ::_exit(5);  // wrote into a read-only directory
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0)
      << "2: cannot drop privileges, 3: message lacks path or reason, 4: wrong exception, "
         "5: no exception";
  fs::permissions(locked, fs::perms::owner_all);
  EXPECT_EQ(read_all(locked / "a.txt"), "old");
  EXPECT_EQ(names_in(locked), std::vector<std::string>{"a.txt"});
}

TEST_F(AtomicFileTest, RenameOntoADirectoryFailsAndRemovesTemporary) {
  const fs::path target = m_dir / "vtk";
  fs::create_directory(target);
  fs::create_directory(target / "inside");  // a non-empty directory cannot be replaced
  try {
    write_file_atomically(target, "x");
    ADD_FAILURE() << "renaming onto a directory did not throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(names_in(m_dir), std::vector<std::string>{"vtk"});
}

TEST_F(AtomicFileTest, CommitTwiceIsALogicError) {
  AtomicFile file(m_dir / "a.txt");
  file << "a";
  file.commit();
  EXPECT_THROW(file.commit(), std::logic_error);
  EXPECT_EQ(read_all(m_dir / "a.txt"), "a");
}

// The real thing: a process killed with SIGKILL in the middle of writing (no
// destructor, no atexit, no flush) must leave the old file exactly as it was.
TEST_F(AtomicFileTest, KilledWriterLeavesOldContentIntact) {
  const fs::path target = m_dir / "fields.vtu";
  const std::string old_content = "old content that must survive\n";
  write_plain(target, old_content);

  std::fflush(nullptr);  // nothing buffered in stdio may be written twice by the child
  const pid_t child = ::fork();
  ASSERT_GE(child, 0) << "fork failed";
  if (child == 0) {
    // Child: no gtest, no MPI, no return into the test runner.
    try {
      AtomicFile file(target);
      const std::string chunk(1 << 20, 'n');
      for (int i = 0; i < 8; ++i)
        file << chunk;  // 8 MiB of a 64 MiB content
      file.flush();
      ::kill(::getpid(), SIGKILL);
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(4);  // not reached: SIGKILL cannot be caught
  }

  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status))
      << "child exited with status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  EXPECT_EQ(WTERMSIG(status), SIGKILL);
  EXPECT_EQ(read_all(target), old_content);

  // The child really wrote: its partial temporary is left next to the target
  // (nothing can clean up after SIGKILL), hidden and never the target itself.
  std::uintmax_t leftover_bytes = 0;
  int leftovers = 0;
  for (const auto& entry : fs::directory_iterator(m_dir)) {
    if (entry.path() == target)
      continue;
    ++leftovers;
    EXPECT_EQ(entry.path().filename().string().front(), '.');
    leftover_bytes = entry.file_size();
  }
  EXPECT_EQ(leftovers, 1);
  EXPECT_EQ(leftover_bytes, std::uintmax_t{8} << 20);
}
