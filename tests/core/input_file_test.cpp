// hamr/core/input_file.hpp: regular files only, at most the limit, never
// blocking, every failure one InputError naming the file.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "expect_input_error.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/input_file.hpp"
#include "test_files.hpp"

namespace hamr {
namespace {

using test::TempDir;

std::string read_error(const std::string& path, std::size_t max_bytes = 1 << 20) {
  const InputError e = test::expect_input_error([&] { (void)read_input_file(path, {"a test file", max_bytes}); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.element(), "file");
  return e.problem();
}

TEST(ReadInputFile, WholeFileUpToTheLimit) {
  TempDir dir("in");
  const std::string p = (dir / "ten.txt").string();
  test::write_text(p, "0123456789");
  EXPECT_EQ(read_input_file(p, {"a test file", 10}), "0123456789");  // exactly the limit
  EXPECT_EQ(read_error(p, 9), "is larger than the limit of 9 bytes for a test file (it has 10 bytes)");
  const std::string empty = (dir / "empty.txt").string();
  test::write_text(empty, "");
  EXPECT_EQ(read_input_file(empty, {"a test file", 10}), "");
}

// A regular file whose size fstat() does not report (procfs) is read up to
// limit + 1 bytes and refused when longer.
TEST(ReadInputFile, UnknownSizeIsBoundedByTheRead) {
  EXPECT_FALSE(read_input_file("/proc/self/status", {"a test file", 1 << 20}).empty());
  EXPECT_EQ(read_error("/proc/self/status", 16), "is larger than the limit of 16 bytes for a test file");
}

TEST(ReadInputFile, NotRegularFiles) {
  TempDir dir("in");
  EXPECT_EQ(read_error(dir.path().string()), "is a directory, not a regular file");
  EXPECT_EQ(read_error("/dev/zero"), "is a character device, not a regular file");
  EXPECT_EQ(read_error("/dev/urandom"), "is a character device, not a regular file");
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(read_error(fifo), "is a FIFO (named pipe), not a regular file");  // returns: O_NONBLOCK
}

TEST(ReadInputFile, OsReasons) {
  TempDir dir("in");
  EXPECT_EQ(read_error((dir / "missing").string()), "cannot be opened (No such file or directory)");
  const std::string p = (dir / "unreadable").string();
  test::write_text(p, "x");
  ASSERT_EQ(::chmod(p.c_str(), 0), 0);
  if (::geteuid() != 0) {  // root reads anyway
    EXPECT_EQ(read_error(p), "cannot be opened (Permission denied)");
  }
  EXPECT_EQ(read_error((dir / "missing" / "x").string()), "cannot be opened (No such file or directory)");
}

TEST(ReadInputFile, SymbolicLinksAreFollowed) {
  TempDir dir("in");
  const std::filesystem::path target = dir / "target.txt", link = dir / "link.txt", to_dev = dir / "dev";
  test::write_text(target, "abc");
  std::filesystem::create_symlink(target, link);
  std::filesystem::create_symlink("/dev/zero", to_dev);
  EXPECT_EQ(read_input_file(link.string(), {"a test file", 10}), "abc");
  EXPECT_EQ(read_error(to_dev.string()), "is a character device, not a regular file");
}

// A path with a NUL byte (possible from Python or a std::string) is refused
// before open(2) could read it only up to the NUL: "a.urdf\0x" never reads
// the file a.urdf.
TEST(ReadInputFile, PathsThatNoFileCanHave) {
  TempDir dir("in");
  const std::string good = (dir / "a.txt").string();
  test::write_text(good, "abc");
  const std::string with_nul = good + std::string("\0.yaml", 6);
  const InputError e = test::expect_input_error([&] { (void)read_input_file(with_nul, {"a test file", 10}); });
  EXPECT_EQ(e.file(), good + "\\x00.yaml");  // printable: the NUL written out
  EXPECT_EQ(e.element(), "file");
  EXPECT_EQ(e.problem(),
            "the path holds a NUL byte (at byte " + std::to_string(good.size()) + "), which no file name can hold");
  const InputError empty = test::expect_input_error([&] { (void)read_input_file("", {"a test file", 10}); });
  EXPECT_EQ(std::string(empty.what()), "'': file: an empty path names no file");
}

// The head of a file: the same checks, at most the bytes asked for.
TEST(ReadInputFile, HeadHasTheSameChecks) {
  TempDir dir("in");
  const std::string p = (dir / "ten.txt").string();
  test::write_text(p, "0123456789");
  EXPECT_EQ(read_input_head(p, {"a test file", 10}, 4), "0123");
  EXPECT_EQ(read_input_head(p, {"a test file", 10}, 100), "0123456789");
  const auto head_error = [&](const std::string& path, std::size_t limit) {
    return test::expect_input_error([&] { (void)read_input_head(path, {"a test file", limit}, 4); }).problem();
  };
  EXPECT_EQ(head_error(p, 9), "is larger than the limit of 9 bytes for a test file (it has 10 bytes)");
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(head_error(fifo, 10), "is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(head_error("/dev/zero", 10), "is a character device, not a regular file");
}

}  // namespace
}  // namespace hamr
