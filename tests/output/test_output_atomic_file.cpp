// Atomic replacement of output files: complete files appear under their final name or nothing
// does, temporaries never outlive a write, and failures name the path and the reason.
#include "support/temp_dir.hpp"
#include "output/atomic_file.hpp"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace capsph;
namespace fs = std::filesystem;

using capsph::testing::TempDir;

using capsph::testing::read_text;
constexpr auto entries = capsph::testing::directory_entries;

// Runs `f`, expecting std::runtime_error whose message contains every one of `parts`.
template <class F>
void expect_failure(F f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    for (const std::string& part : parts)
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "'" << part << "' not in: " << e.what();
  }
}

TEST(AtomicFile, TemporaryIsAHiddenSiblingNamedByPid) {
  EXPECT_EQ(temporary_path_for("/a/b/series.csv"),
            fs::path("/a/b/.series.csv.tmp." + std::to_string(getpid())));
}

TEST(AtomicFile, WritesAndReplacesLeavingOnlyTheFinalFile) {
  TempDir dir;
  const fs::path path = dir.path() / "out.txt";
  std::string binary("a\0b\n", 4);
  write_text_atomically(path, binary);
  EXPECT_EQ(read_text(path), binary);
  write_text_atomically(path, "second version\n");
  EXPECT_EQ(read_text(path), "second version\n");
  write_text_atomically(path, "");
  EXPECT_EQ(fs::file_size(path), 0u);
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, WriterThatThrowsLeavesNothingAndKeepsTheOldVersion) {
  TempDir dir;
  const fs::path fresh = dir.path() / "fresh.bin", old = dir.path() / "old.bin";
  write_text_atomically(old, "complete old version");
  for (const fs::path& path : {fresh, old})
    expect_failure(
        [&] {
          write_file_atomically(path, [](const fs::path& temp) {
            std::ofstream(temp) << "half";  // part of the content, then a failure
            throw std::runtime_error("simulated failure");
          });
        },
        {path.string(), "simulated failure"});
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"old.bin"});
  EXPECT_EQ(read_text(old), "complete old version");
}

TEST(AtomicFile, RenameOntoADirectoryFails) {
  TempDir dir;
  const fs::path path = dir.path() / "taken";
  fs::create_directory(path);
  expect_failure([&] { write_text_atomically(path, "x"); }, {path.string(), "rename"});
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"taken"});
  EXPECT_TRUE(fs::is_directory(path));
}

TEST(AtomicFile, NonexistentUncreatableDirectory) {
  TempDir dir;
  write_text_atomically(dir.path() / "file", "x");
  const fs::path below_file = dir.path() / "file" / "sub";
  expect_failure([&] { ensure_directory(below_file); }, {below_file.string()});
  expect_failure([&] { write_text_atomically(below_file / "a.txt", "x"); },
                 {(below_file / "a.txt").string()});
  const fs::path missing = dir.path() / "missing" / "a.txt";
  expect_failure([&] { write_text_atomically(missing, "x"); },
                 {missing.string(), "No such file or directory"});
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"file"});
  expect_failure([&] { ensure_directory(dir.path() / "file"); }, {(dir.path() / "file").string()});
}

// Root writes through permission bits, so as root the attempt runs in a child process that
// has dropped to the unprivileged user "nobody" (uid 65534).
TEST(AtomicFile, UnwritableDirectory) {
  TempDir dir;
  const fs::path locked = dir.path() / "locked";
  fs::create_directory(locked);
  fs::permissions(dir.path(), fs::perms::owner_all | fs::perms::others_read |
                                  fs::perms::others_exec | fs::perms::group_read |
                                  fs::perms::group_exec);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::others_read |
                              fs::perms::others_exec | fs::perms::group_read |
                              fs::perms::group_exec);
  const fs::path path = locked / "a.txt";
  const auto attempt = [&path]() -> bool {
    try {
      write_text_atomically(path, "x");
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      return what.find(path.string()) != std::string::npos &&
             what.find("Permission denied") != std::string::npos;
    }
    return false;
  };
  if (geteuid() != 0) {
    EXPECT_TRUE(attempt());
  } else {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      if (setgid(65534) != 0 || setuid(65534) != 0) _exit(2);
      _exit(attempt() ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_NE(WEXITSTATUS(status), 2) << "cannot drop privileges";
    EXPECT_EQ(WEXITSTATUS(status), 0) << "no exception, or one without path and reason";
  }
  fs::permissions(locked, fs::perms::owner_all);
  EXPECT_TRUE(entries(locked).empty());
}

// A full disk, simulated by a file-size limit (binding root too); SIGXFSZ is ignored meanwhile
// so the write fails with EFBIG instead of killing the process.
TEST(AtomicFile, WriteFailingMidwayKeepsTheOldVersion) {
  TempDir dir;
  const fs::path path = dir.path() / "big.txt";
  write_text_atomically(path, "old");
  {
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit old_limit{};
    getrlimit(RLIMIT_FSIZE, &old_limit);
    rlimit limit = old_limit;
    limit.rlim_cur = 4096;
    setrlimit(RLIMIT_FSIZE, &limit);
    expect_failure([&] { write_text_atomically(path, std::string(100000, 'x')); },
                   {path.string(), "File too large"});
    setrlimit(RLIMIT_FSIZE, &old_limit);
    std::signal(SIGXFSZ, old_handler);
  }
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"big.txt"});
  EXPECT_EQ(read_text(path), "old");
}

}  // namespace
