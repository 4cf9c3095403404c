#pragma once
// Shared helpers of the hamr::campaign tests: temporary directories, campaign
// files written from YAML text, the short test mission (tests/campaign/data/
// short_mission.yaml: the reference octorotor and controller of Salazar et
// al. 2020 on a 150 s path) and the reference campaign.

#include <atomic>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/executor.hpp"
#include "hamr/core/error.hpp"

#include "expect_input_error.hpp"
#include "test_files.hpp"

namespace hamr::campaign::test {

namespace fs = std::filesystem;

inline const std::string kShortMission = HAMR_CAMPAIGN_TEST_DATA "/short_mission.yaml";
inline const std::string kReferenceCampaign = HAMR_SOURCE_DIR "/examples/octorotor_reference/campaign.yaml";
inline const std::string kReferenceMission = HAMR_SOURCE_DIR "/examples/octorotor_reference/mission.yaml";

using hamr::test::read_text;
using hamr::test::TempDir;
using hamr::test::write_text;

/// Writes a campaign file dir/name: "mission: <mission>" followed by `body`.
inline std::string write_campaign(const TempDir& dir, const std::string& name, const std::string& body,
                                  const std::string& mission = kShortMission) {
  const fs::path p = dir.path() / name;
  write_text(p, "mission: " + mission + "\n" + body);
  return p.string();
}

using hamr::test::expect_input_error;

/// A campaign of 72 runs for the quick stand-in flights (every single and
/// double failure at 120 s of the short mission, Nominal and B), loaded once.
inline const Campaign& quick_campaign() {
  static const TempDir dir("quick");
  static const Campaign c = load_campaign(
      write_campaign(dir, "c.yaml", "fault_sets: {sizes: [1, 2]}\nfault_times: [120]\npolicies: [Nominal, B]\n"));
  return c;
}

/// A simple command (program and arguments, shell-quoted) started in the
/// background as this process's child: /bin/sh -c "exec COMMAND" with stdin
/// from /dev/null and stdout, stderr into scratch/NAME.out and NAME.err, so
/// that pid() is the program's. wait() returns its exit status (-1 when it
/// did not exit normally). Killed by the destructor when still running.
class Background {
 public:
  Background(const std::string& command, const fs::path& scratch, const std::string& name)
      : out_(scratch / (name + ".out")), err_(scratch / (name + ".err")) {
    const std::string cmd = "exec " + command + " >" + hamr::test::shell_quote(out_.string()) + " 2>" +
                            hamr::test::shell_quote(err_.string()) + " </dev/null";
    pid_ = ::fork();
    if (pid_ == 0) {
      ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    if (pid_ < 0) throw std::runtime_error("fork failed");
  }
  ~Background() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      wait();
    }
  }
  Background(const Background&) = delete;
  Background& operator=(const Background&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int sig) const { ::kill(pid_, sig); }

  int wait() {
    int raw = 0;
    while (::waitpid(pid_, &raw, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  std::string err() const { return read_text(err_); }

 private:
  fs::path out_, err_;
  pid_t pid_ = -1;
};

/// Waits (up to `seconds`) until `p` exists; whether it does.
inline bool wait_for_file(const fs::path& p, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!fs::exists(p)) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

/// A stand-in for mission::fly that simulates nothing (the tests of the
/// drivers and the store count and move runs; the flights themselves are
/// tested in executor_test.cpp): a run whose faults include rotor 1 loses
/// control 0.5 s after the fault, every other run keeps control to 150 s;
/// R_s(t_f) = 1 / (1 + the number of faults). Each call first sleeps `pause`.
inline Flight quick_flight(std::chrono::milliseconds pause = std::chrono::milliseconds(0)) {
  return [pause](const mission::MissionModel&, const mission::ScenarioConfig& s, const mission::CaseConfig& cc,
                 const mission::FlyOptions&) {
    if (pause.count() > 0) std::this_thread::sleep_for(pause);
    mission::RunResult r;
    r.scenario = s.name;
    r.case_name = cc.name;
    r.final_time = 150.0;
    r.R_s_tf = 1.0 / (1.0 + static_cast<double>(s.faults.size()));
    for (const auto& f : s.faults) {
      if (f.rotor == 1) {
        r.lost_control_at = f.time + 0.5;
        r.lost_control_reason = "attitude limit exceeded";
        r.final_time = *r.lost_control_at;
      }
    }
    r.steps = 100;
    return r;
  };
}

}  // namespace hamr::campaign::test
