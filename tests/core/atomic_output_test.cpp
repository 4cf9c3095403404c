// hamr::AtomicOutput: outputs appear together or not at all, never through a
// symbolic link, only inside the output directory, with the OS reason in
// every error.

#include "hamr/core/atomic_output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <ctime>
#include <optional>
#include <string>
#include <vector>

#include "test_files.hpp"

namespace hamr {
namespace {

namespace fs = std::filesystem;
using test::listing;
using test::read_text;
using test::TempDir;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicOutput, CommitPutsEveryFileInPlaceAndLeavesNoStaging) {
  TempDir tmp("atomic");
  const fs::path root = tmp / "out/nested";  // created with its parent
  std::vector<fs::path> written;
  {
    AtomicOutput out(root);
    EXPECT_TRUE(fs::is_directory(root));
    out.write("table.md", "# t\n");
    out.write("runs/a.csv", "1,2\n");
    out.write("runs/b.csv", std::string(1 << 20, 'x'));  // larger than a pipe or a page
    EXPECT_FALSE(fs::exists(root / "table.md")) << "nothing is visible before commit";
    EXPECT_TRUE(out.has("runs/a.csv"));
    EXPECT_FALSE(out.has("runs/c.csv"));
    written = out.commit();
  }
  EXPECT_EQ(written, (std::vector<fs::path>{root / "table.md", root / "runs/a.csv", root / "runs/b.csv"}));
  EXPECT_EQ(listing(root), (std::vector<std::string>{"runs", "table.md"}));
  EXPECT_EQ(listing(root / "runs"), (std::vector<std::string>{"a.csv", "b.csv"}));
  EXPECT_EQ(read_text(root / "runs/a.csv"), "1,2\n");
  EXPECT_EQ(read_text(root / "runs/b.csv").size(), std::size_t{1} << 20);
}

TEST(AtomicOutput, WithoutCommitNothingIsLeftAndCreatedDirectoriesGo) {
  TempDir tmp("atomic");
  {
    AtomicOutput out(tmp / "new/dir");
    out.write("a.txt", "a");
    out.write("sub/b.txt", "b");
  }
  EXPECT_TRUE(listing(tmp.path()).empty()) << "the directories made for the output are removed again";

  fs::create_directory(tmp / "existing");
  test::write_text(tmp / "existing/a.txt", "old");
  {
    AtomicOutput out(tmp / "existing");
    out.write("a.txt", "new");
  }
  EXPECT_EQ(listing(tmp / "existing"), std::vector<std::string>{"a.txt"});
  EXPECT_EQ(read_text(tmp / "existing/a.txt"), "old");
}

TEST(AtomicOutput, StagingDirectoriesArePrivateAndUnpredictable) {
  TempDir tmp("atomic");
  AtomicOutput a(tmp.path()), b(tmp.path());
  const fs::path sa = a.staging_dir(), sb = b.staging_dir();
  EXPECT_NE(sa, sb);
  EXPECT_EQ(sa.parent_path(), tmp.path());
  EXPECT_EQ(sa.filename().string().rfind(".hamr-staging-", 0), 0u) << sa;
  EXPECT_EQ(sa.filename().string().size(), std::string(".hamr-staging-XXXXXX").size());
  struct stat st {};
  ASSERT_EQ(::stat(sa.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0700u);
}

// What an interrupted command left is removed by the next one in the same
// directory, and only that: a staging directory whose owner lives (it holds
// the directory's flock) is left alone, as is an unmarked one younger than a
// minute (its owner may be between mkdtemp and its lock), a symbolic link of
// that name and every other entry.
TEST(AtomicOutput, StaleStagingDirectoriesAreRemovedAndLiveOnesKept) {
  TempDir tmp("atomic");
  const fs::path dir = tmp.path();
  std::optional<AtomicOutput> live(std::in_place, dir);
  const fs::path live_staging = live->staging_dir();
  EXPECT_TRUE(fs::exists(live_staging / ".owner"));
  // A killed owner's: marked, nobody holds its lock.
  const fs::path killed = dir / ".hamr-staging-killed";
  fs::create_directories(killed / "runs");
  test::write_text(killed / ".owner", "12345\n");
  test::write_text(killed / "runs" / "a.csv", "half");
  // Unmarked: fresh (kept) and two minutes old (an older hamr's: removed).
  const fs::path fresh = dir / ".hamr-staging-fresh", old = dir / ".hamr-staging-old";
  fs::create_directories(fresh);
  fs::create_directories(old);
  const struct timespec times[2] = {{std::time(nullptr) - 120, 0}, {std::time(nullptr) - 120, 0}};
  ASSERT_EQ(::utimensat(AT_FDCWD, old.c_str(), times, 0), 0);
  // Not ours: a link named like a staging directory, and a file.
  const fs::path target = dir / "target";
  fs::create_directories(target);
  test::write_text(target / ".owner", "x");
  fs::create_directory_symlink(target, dir / ".hamr-staging-link");
  test::write_text(dir / "keep.txt", "x");

  EXPECT_EQ(remove_stale_staging(dir), 2u);
  EXPECT_FALSE(fs::exists(killed));
  EXPECT_FALSE(fs::exists(old));
  EXPECT_TRUE(fs::exists(fresh));
  EXPECT_TRUE(fs::exists(live_staging / ".owner")) << "a live owner's staging directory was removed";
  EXPECT_TRUE(fs::is_symlink(dir / ".hamr-staging-link"));
  EXPECT_TRUE(fs::exists(target / ".owner"));
  EXPECT_TRUE(fs::exists(dir / "keep.txt"));
  // A new AtomicOutput does the same on its way in; the live one still commits.
  fs::create_directories(killed);
  test::write_text(killed / ".owner", "12345\n");
  {
    AtomicOutput next(dir);
    EXPECT_FALSE(fs::exists(killed));
    next.write("b.txt", "b");
    next.commit();
  }
  live->write("a.txt", "a");
  live->commit();
  live.reset();
  EXPECT_EQ(read_text(dir / "a.txt"), "a");
  EXPECT_EQ(read_text(dir / "b.txt"), "b");
}

// A symbolic link planted where an output goes is replaced, never followed:
// the file it points to keeps its content.
TEST(AtomicOutput, PlantedSymlinkAtATargetIsReplacedNotFollowed) {
  TempDir tmp("atomic");
  const fs::path victim = tmp / "victim.txt";
  test::write_text(victim, "precious");
  fs::create_directories(tmp / "out/runs");
  fs::create_symlink(victim, tmp / "out/runs/a.csv");
  fs::create_symlink(victim, tmp / "out/table.md");
  {
    AtomicOutput out(tmp / "out");
    out.write("runs/a.csv", "new a");
    out.write("table.md", "new table");
    out.commit();
  }
  EXPECT_EQ(read_text(victim), "precious");
  EXPECT_FALSE(fs::is_symlink(tmp / "out/runs/a.csv"));
  EXPECT_EQ(read_text(tmp / "out/runs/a.csv"), "new a");
  EXPECT_EQ(read_text(tmp / "out/table.md"), "new table");
}

// A symbolic link planted as a directory inside the output directory would
// lead outside it: refused before anything is moved.
TEST(AtomicOutput, SymlinkedSubdirectoryIsRefusedBeforeAnythingMoves) {
  TempDir tmp("atomic");
  fs::create_directories(tmp / "elsewhere");
  fs::create_directories(tmp / "out");
  fs::create_directory_symlink(tmp / "elsewhere", tmp / "out/runs");
  {
    AtomicOutput out(tmp / "out");
    out.write("table.md", "t");
    out.write("runs/a.csv", "a");
    const std::string e = error_of([&] { out.commit(); });
    EXPECT_NE(e.find((tmp / "out/runs").string() + ": is a symbolic link"), std::string::npos) << e;
  }
  EXPECT_TRUE(listing(tmp / "elsewhere").empty());
  EXPECT_EQ(listing(tmp / "out"), std::vector<std::string>{"runs"}) << "table.md was not moved either";
}

TEST(AtomicOutput, DirectoryInTheWayIsAnErrorAndMovesNothing) {
  TempDir tmp("atomic");
  fs::create_directories(tmp / "out/b.txt/blocker");
  {
    AtomicOutput out(tmp / "out");
    out.write("a.txt", "a");
    out.write("b.txt", "b");
    const std::string e = error_of([&] { out.commit(); });
    EXPECT_NE(e.find("b.txt: cannot replace it: is a directory"), std::string::npos) << e;
  }
  EXPECT_EQ(listing(tmp / "out"), std::vector<std::string>{"b.txt"});
  EXPECT_TRUE(fs::is_directory(tmp / "out/b.txt/blocker"));
}

TEST(AtomicOutput, OutputPathsStayInsideTheOutputDirectory) {
  TempDir tmp("atomic");
  AtomicOutput out(tmp.path());
  for (const char* bad : {"", "../x", "/etc/passwd", "a/../../x", "a/./b", "a//b", ".hidden", "runs/.x", "a/"}) {
    SCOPED_TRACE(bad);
    const std::string e = error_of([&] { out.write(bad, "x"); });
    EXPECT_NE(e.find("output path"), std::string::npos) << e;
  }
  EXPECT_NE(error_of([&] { out.write(std::string("a\0b", 3), "x"); }).find("NUL"), std::string::npos);
  EXPECT_NE(error_of([&] { out.write(std::string(NAME_MAX + 1, 'n'), "x"); }).find("longer than"), std::string::npos);
  EXPECT_NE(error_of([&] { (void)out.staging_dir("../up"); }).find("output path"), std::string::npos);
  out.commit();
  EXPECT_TRUE(listing(tmp.path()).empty()) << "a rejected path leaves nothing, not even a truncated name";
}

TEST(AtomicOutput, NamesThatDifferOnlyInCaseAreOneFileSomewhere) {
  TempDir tmp("atomic");
  AtomicOutput out(tmp.path());
  out.write("runs/Astar.csv", "1");
  const std::string e = error_of([&] { out.write("runs/ASTAR.csv", "2"); });
  EXPECT_NE(e.find("'runs/Astar.csv' and 'runs/ASTAR.csv' differ only in case"), std::string::npos) << e;
  EXPECT_NE(error_of([&] { out.write("runs/Astar.csv", "3"); }).find("output written twice"), std::string::npos);
}

TEST(AtomicOutput, ExternalProgramsWriteIntoTheStagingDirectory) {
  TempDir tmp("atomic");
  {
    AtomicOutput out(tmp / "out");
    const fs::path plots = out.staging_dir("plots");
    test::write_text(plots / "fig.svg", "<svg/>");
    out.adopt("plots/fig.svg");
    EXPECT_NE(
        error_of([&] { out.adopt("plots/missing.png"); }).find("plots/missing.png: was not produced: No such file"),
        std::string::npos);
    fs::create_symlink(tmp / "out", plots / "link.png");
    EXPECT_NE(error_of([&] { out.adopt("plots/link.png"); }).find("was not produced"), std::string::npos);
    out.commit();
  }
  EXPECT_EQ(listing(tmp / "out"), std::vector<std::string>{"plots"});
  EXPECT_EQ(listing(tmp / "out/plots"), std::vector<std::string>{"fig.svg"});
  EXPECT_EQ(read_text(tmp / "out/plots/fig.svg"), "<svg/>");
}

TEST(AtomicOutput, UnusableOutputDirectoriesAreErrorsWithTheReason) {
  TempDir tmp("atomic");
  test::write_text(tmp / "a_file", "x");
  std::string e = error_of([&] { AtomicOutput out(tmp / "a_file"); });
  EXPECT_NE(e.find("a_file: is not a directory"), std::string::npos) << e;
  e = error_of([&] { AtomicOutput out(tmp / "a_file/sub"); });
  EXPECT_NE(e.find("a_file/sub: cannot use as the output directory: Not a directory"), std::string::npos) << e;
  e = error_of([&] { AtomicOutput out(""); });
  EXPECT_NE(e.find("empty path"), std::string::npos) << e;
  EXPECT_EQ(listing(tmp.path()), std::vector<std::string>{"a_file"});
}

TEST(AtomicOutput, TrailingSlashAndDotPathsAreTheSameDirectory) {
  TempDir tmp("atomic");
  {
    AtomicOutput out(tmp.path().string() + "/x/./y/");
    EXPECT_EQ(out.root(), tmp / "x/y");
    out.write("f", "1");
    out.commit();
  }
  EXPECT_EQ(read_text(tmp / "x/y/f"), "1");
}

}  // namespace
}  // namespace hamr
