// hamr::run_process: programs run from an argument vector (no shell), in the
// given working directory, with standard input, output and error handled,
// their exit status, signal or time-out reported.

#include "hamr/core/process.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "hamr/core/parallel.hpp"
#include "hostile_names.hpp"
#include "test_files.hpp"

namespace hamr {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

std::string start_error(const ProcessSpec& spec) {
  try {
    (void)run_process(spec);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// Each argument reaches the program as one word, as written: nothing is run.
TEST(RunProcess, ArgumentsAreNeverInterpreted) {
  TempDir tmp("process");
  const std::string canary = (tmp / "CANARY").string();
  for (const auto& h : test::hostile_names(canary)) {
    if (h.text.find('\0') != std::string::npos) continue;  // an argument ends at NUL
    const ProcessResult r = run_process({.argv = {"printf", "%s", h.text}, .cwd = tmp.path(), .capture_output = true});
    EXPECT_EQ(r.exit_status, 0) << h.label << ": " << r.err;
    EXPECT_EQ(r.out, h.text) << h.label;
  }
  EXPECT_FALSE(fs::exists(canary));
}

TEST(RunProcess, RunsInTheWorkingDirectory) {
  TempDir tmp("process");
  const ProcessResult r = run_process({.argv = {"pwd"}, .cwd = tmp.path(), .capture_output = true});
  ASSERT_TRUE(r.ok()) << r.reason();
  EXPECT_EQ(fs::path(r.out.substr(0, r.out.size() - 1)), fs::canonical(tmp.path()));
}

TEST(RunProcess, InputOutputAndErrorOfAnyLength) {
  std::string big(3 << 20, 'x');  // far beyond a pipe's buffer, both ways at once
  for (std::size_t i = 0; i < big.size(); i += 997) big[i] = '\n';
  const ProcessResult r = run_process({.argv = {"cat"}, .input = big, .capture_output = true});
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_TRUE(r.out == big);
  // A program that never reads its input does not kill us with SIGPIPE.
  const ProcessResult t = run_process({.argv = {"true"}, .input = big});
  EXPECT_EQ(t.exit_status, 0);
  // Standard error is kept up to 64 KiB.
  const ProcessResult e = run_process({.argv = {"sh", "-c", "head -c 200000 /dev/zero | tr '\\0' e >&2"}});
  EXPECT_EQ(e.err.size(), 64u * 1024u);
}

TEST(RunProcess, ExitStatusSignalAndReason) {
  ProcessResult r = run_process({.argv = {"sh", "-c", "echo first >&2; echo 'the last  line' >&2; exit 3"}});
  EXPECT_EQ(r.exit_status, 3);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.reason(), "exit status 3: the last  line");
  r = run_process({.argv = {"sh", "-c", "printf 'bad\\033[31m\\n\\n' >&2; exit 1"}});
  EXPECT_EQ(r.reason(), "exit status 1: bad\\x1b[31m");
  r = run_process({.argv = {"sh", "-c", "kill -SEGV $$"}});
  EXPECT_EQ(r.exit_status, -1);
  EXPECT_EQ(r.signal, 11);
  EXPECT_EQ(r.reason().rfind("killed by signal 11", 0), 0u) << r.reason();
}

TEST(RunProcess, ATimeoutKillsTheProgram) {
  const ProcessResult r = run_process({.argv = {"sleep", "30"}, .timeout = std::chrono::milliseconds(200)});
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.ok());
  EXPECT_LT(r.seconds, 10.0);
  EXPECT_EQ(r.reason().rfind("timed out after", 0), 0u) << r.reason();
  // One that closes its outputs and keeps running is killed too.
  const ProcessResult q =
      run_process({.argv = {"sh", "-c", "exec >/dev/null 2>&1; sleep 30"}, .timeout = std::chrono::milliseconds(200)});
  EXPECT_TRUE(q.timed_out);
}

TEST(RunProcess, ProgramsThatCannotStartAreErrorsWithTheReason) {
  EXPECT_EQ(start_error({.argv = {"hamr-no-such-program"}}), "hamr-no-such-program: program not found on PATH");
  const std::string e = start_error({.argv = {"true"}, .cwd = "/nonexistent/dir"});
  EXPECT_NE(e.find("(in /nonexistent/dir): cannot start: No such file or directory"), std::string::npos) << e;
}

TEST(FindProgram, SearchesPathButNeverTheWorkingDirectory) {
  EXPECT_TRUE(find_program("sh").has_value());
  EXPECT_EQ(find_program("/bin/sh"), fs::path("/bin/sh"));
  EXPECT_FALSE(find_program("hamr-no-such-program").has_value());
  EXPECT_FALSE(find_program("").has_value());
  // An empty PATH entry (the working directory in POSIX) is skipped.
  TempDir tmp("process");
  const fs::path fake = tmp / "hamr-fake-tool";
  test::write_text(fake, "#!/bin/sh\n");
  fs::permissions(fake, fs::perms::owner_all);
  const fs::path previous = fs::current_path();
  const std::string old_path = std::getenv("PATH");
  fs::current_path(tmp.path());
  ::setenv("PATH", (":" + old_path).c_str(), 1);
  EXPECT_FALSE(find_program("hamr-fake-tool").has_value());
  ::setenv("PATH", (tmp.path().string() + ":" + old_path).c_str(), 1);
  EXPECT_EQ(find_program("hamr-fake-tool"), fake);
  ::setenv("PATH", old_path.c_str(), 1);
  fs::current_path(previous);
}

// Programs started at once from several threads: each gets its own pipes only.
TEST(RunProcess, ConcurrentRunsKeepTheirOwnStreams) {
  std::vector<std::string> out(16);
  parallel_for(out.size(), 4, [&](std::size_t i) {
    out[i] =
        run_process(
            {.argv = {"cat"}, .input = std::string(100000 + i, 'a' + static_cast<char>(i)), .capture_output = true})
            .out;
  });
  for (std::size_t i = 0; i < out.size(); ++i)
    EXPECT_TRUE(out[i] == std::string(100000 + i, 'a' + static_cast<char>(i))) << i;
}

}  // namespace
}  // namespace hamr
