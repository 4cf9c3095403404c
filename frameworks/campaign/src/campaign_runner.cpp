#include "hamr/campaign/campaign_runner.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "hamr/campaign/work_sharing.hpp"
#include "hamr/core/error.hpp"

namespace hamr::campaign {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPartialTag = "# hamr campaign partial results";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Writes `text` to `path` via a temporary file renamed into place.
void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

/// The record's plan echo matches the plan's run of the same index.
bool matches_plan(const Campaign& c, const RunRecord& r) {
  if (r.index >= c.plan.size()) return false;
  const RunPlan& p = c.plan;
  const PlannedRun& run = p.runs[r.index];
  const mission::CaseConfig& cc = p.cases[run.case_index];
  const Prediction& q = p.predictions[run.fault_set];
  return r.fault_set == p.fault_sets[run.fault_set] && r.fault_time == p.fault_times[run.fault_time] &&
         r.detection_delay == p.detection_delays[run.delay] && r.effectiveness == p.effectiveness &&
         r.case_name == cc.name && r.policy == cc.policy && r.algorithm2 == cc.algorithm2 && r.sample == run.sample &&
         r.initial_reliability == p.initial_reliabilities[run.sample] && r.prediction.controllable == q.controllable &&
         r.prediction.acai == q.acai && r.prediction.rank == q.rank && r.prediction.exact == q.exact;
}

void sort_by_index(std::vector<RunRecord>& records) {
  std::sort(records.begin(), records.end(), [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
}

/// 64-bit FNV-1a of the run indices (sorted): ranks compare what they read.
std::uint64_t digest(const std::vector<RunRecord>& sorted) {
  std::uint64_t h = 14695981039346656037ull;
  for (const RunRecord& r : sorted) {
    std::uint64_t v = r.index;
    for (int b = 0; b < 8; ++b, v >>= 8) h = (h ^ (v & 0xffu)) * 1099511628211ull;
  }
  return h;
}

std::string results_text(const Campaign& c, const std::vector<RunRecord>& sorted) {
  std::string s = csv_header(c.plan.rotor_count) + "\n";
  for (const RunRecord& r : sorted) s += csv_line(r) + "\n";
  return s;
}

}  // namespace

std::string partial_header(const Campaign& c) {
  return std::string(kPartialTag) + "; fingerprint " + c.fingerprint + "; runs " + std::to_string(c.plan.size());
}

std::vector<RunRecord> read_partial(const Campaign& c, const fs::path& file) {
  std::vector<RunRecord> out;
  if (!fs::exists(file)) return out;
  const std::string text = read_text(file);
  // Complete lines only: whatever follows the last newline was cut off.
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1) {
    lines.push_back(text.substr(start, nl - start));
  }
  if (lines.empty()) return out;  // not even a header line: nothing was finished
  if (lines[0] != partial_header(c)) {
    if (lines[0].rfind(kPartialTag, 0) == 0) {
      throw InputError(file.string(), "line 1",
                       "holds results of another campaign (" + lines[0].substr(std::string(kPartialTag).size() + 2) +
                           "; this one has fingerprint " + c.fingerprint + ", runs " + std::to_string(c.plan.size()) +
                           "): delete it or choose another output directory");
    }
    throw InputError(file.string(), "line 1", "is not a hamr campaign partial results file");
  }
  if (lines.size() < 2) return out;
  if (lines[1] != csv_header(c.plan.rotor_count)) {
    throw InputError(file.string(), "line 2", "is not the CSV header of this campaign");
  }
  std::vector<char> seen(c.plan.size(), 0);
  for (std::size_t k = 2; k < lines.size(); ++k) {
    auto r = parse_csv_line(lines[k], c.plan.rotor_count);
    if (!r || !matches_plan(c, *r) || seen[r->index]) continue;  // damaged or repeated: fly it again
    seen[r->index] = 1;
    out.push_back(std::move(*r));
  }
  return out;
}

nlohmann::json campaign_summary(const Campaign& c, const std::vector<RunRecord>& records) {
  const RunPlan& p = c.plan;
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& cc : p.cases) {
    cases.push_back({{"name", cc.name}, {"policy", cc.policy}, {"algorithm2", cc.algorithm2},
                     {"redefine_on_bounds", cc.redefine_on_bounds}});
  }
  nlohmann::json sets = nlohmann::json::array();
  for (std::size_t f = 0; f < p.fault_sets.size(); ++f) {
    const Prediction& q = p.predictions[f];
    sets.push_back({{"rotors", numbers(p.fault_sets[f])},
                    {"predicted", q.controllable ? "controllable" : "uncontrollable"},
                    {"acai", q.acai},
                    {"rank", q.rank},
                    {"exact", q.exact}});
  }
  nlohmann::json j = summary_json(records);
  j["campaign"] = c.config.file;
  j["mission"] = c.mission.file;
  j["airframe"] = c.airframe.airframe.name;
  j["rotor_count"] = p.rotor_count;
  j["fingerprint"] = c.fingerprint;
  j["plan"] = {{"fault_sets", sets},
               {"fault_times", p.fault_times},
               {"detection_delays", p.detection_delays},
               {"effectiveness", p.effectiveness},
               {"initial_reliability_samples", p.random_initial_reliability ? p.initial_reliabilities.size() : 0},
               {"cases", cases},
               {"runs", p.size()}};
  return j;
}

fs::path partial_file(const fs::path& dir, int rank, int size) {
  return size == 1 ? dir / "results.partial.csv" : dir / ("results.partial." + std::to_string(rank) + ".csv");
}

std::vector<fs::path> partial_files(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec && fs::exists(dir)) throw std::runtime_error("cannot list " + dir.string() + ": " + ec.message());
  for (const auto& e : it) {
    const std::string name = e.path().filename().string();
    const std::string head = "results.partial", tail = ".csv";
    if (name.size() < head.size() + tail.size() || name.rfind(head, 0) != 0 ||
        name.compare(name.size() - tail.size(), tail.size(), tail) != 0) {
      continue;
    }
    const std::string middle = name.substr(head.size(), name.size() - head.size() - tail.size());
    const bool numbered = middle.size() >= 2 && middle[0] == '.' &&
                          std::all_of(middle.begin() + 1, middle.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    if (middle.empty() || numbered) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<RunRecord> read_partials(const Campaign& c, const fs::path& dir) {
  std::vector<RunRecord> out;
  std::vector<char> seen(c.plan.size(), 0);
  for (const fs::path& file : partial_files(dir)) {
    for (RunRecord& r : read_partial(c, file)) {
      if (seen[r.index]) continue;
      seen[r.index] = 1;
      out.push_back(std::move(r));
    }
  }
  sort_by_index(out);
  return out;
}

CampaignStatus run_campaign(const Campaign& c, const fs::path& dir, const RunOptions& options) {
  using clock = std::chrono::steady_clock;
  ProcessGroup alone;
  ProcessGroup& group = options.group ? *options.group : alone;
  const int rank = group.rank(), size = group.size();
  const fs::path own = partial_file(dir, rank, size);
  const fs::path results = dir / "results.csv";
  const fs::path summary = dir / "summary.json";

  CampaignStatus st;
  st.total = c.plan.size();
  st.ranks = size;

  // 1. Every rank reads every partial file; all must have read the same runs.
  std::vector<RunRecord> earlier;
  group.run_phase([&] {
    fs::create_directories(dir);
    earlier = read_partials(c, dir);
  });
  const bool same = group.same_everywhere(digest(earlier));
  group.run_phase([&] {
    if (!same) {
      throw std::runtime_error(dir.string() + ": the ranks found different finished runs in the partial files; the "
                               "output directory must be on a file system shared by every rank");
    }
  });
  st.resumed = earlier.size();
  std::vector<char> done(st.total, 0);
  for (const RunRecord& r : earlier) done[r.index] = 1;
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < st.total; ++i) {
    if (!done[i]) todo.push_back(i);
  }
  const std::size_t to_fly = options.max_runs ? std::min(options.max_runs, todo.size()) : todo.size();
  todo.resize(to_fly);
  std::vector<RunRecord> flown_here;  // alone: the records of this call
  if (!todo.empty()) {
    // 2. Rank 0 rewrites every accepted line into its own file (dropping a
    // cut-off tail and repeats), then removes the other partial files and the
    // stale final files (they would disagree with the partial files).
    group.run_phase([&] {
      if (rank != 0) return;
      std::error_code ec;
      fs::remove(results, ec);
      fs::remove(summary, ec);
      std::string text = partial_header(c) + "\n" + csv_header(c.plan.rotor_count) + "\n";
      for (const RunRecord& r : earlier) text += csv_line(r) + "\n";
      write_atomically(own, text);
      for (const fs::path& f : partial_files(dir)) {
        if (f != own) fs::remove(f);
      }
    });
    // 3. The other ranks start their own files; every rank then appends one
    // flushed line per finished run.
    std::FILE* out = nullptr;
    struct Closer {
      std::FILE*& f;
      ~Closer() {
        if (f) std::fclose(f);
      }
    } closer{out};
    group.run_phase([&] {
      if (rank != 0) write_atomically(own, partial_header(c) + "\n" + csv_header(c.plan.rotor_count) + "\n");
      out = std::fopen(own.string().c_str(), "ab");
      if (!out) throw std::runtime_error("cannot append to " + own.string());
    });

    // 4. Fly.
    const auto t0 = clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
    // The campaign's progress so far (without the last record), for options.progress.
    const auto progress_now = [&] {
      Progress pr;
      pr.finished = st.resumed + st.flown;
      pr.total = st.total;
      pr.resumed = st.resumed;
      pr.to_fly = to_fly;
      pr.flown = st.flown;
      pr.elapsed = elapsed();
      return pr;
    };
    ExecuteOptions eo;
    eo.threads = options.threads;
    eo.flight = options.flight;
    const auto append = [&](const RunRecord& r) {
      const std::string line = csv_line(r) + "\n";
      if (std::fputs(line.c_str(), out) < 0 || std::fflush(out) != 0) {
        throw std::runtime_error("cannot append to " + own.string());
      }
    };
    if (size == 1) {
      eo.cancel = options.cancel;
      execute(c, todo, eo, [&](RunRecord&& r) {
        append(r);
        flown_here.push_back(std::move(r));
        ++st.flown;
        if (options.progress) {
          Progress pr = progress_now();
          pr.last = &flown_here.back();
          options.progress(pr);
        }
      });
    } else {
      // The runs are handed out on demand (work_sharing.hpp): the flights run
      // on a thread of their own and pull from `queue`; this thread
      // exchanges with the other ranks, every round, the counts and how many
      // more runs each rank wants, and queues its part of hand_out().
      const int threads = worker_threads(eo);
      RunQueue queue;
      std::size_t cursor = 0;  // todo[0, cursor) handed out: the same on every rank
      std::atomic<bool> stop{false};
      std::atomic<std::uint64_t> flown{0};
      std::mutex mutex;
      std::condition_variable finished_cv;
      bool finished = false;
      std::exception_ptr failure;
      eo.cancel = &stop;
      std::thread flyer([&] {
        std::exception_ptr e;
        try {
          execute(c, queue, eo, [&](RunRecord&& r) {
            append(r);
            ++flown;
          });
        } catch (...) {
          e = std::current_exception();
        }
        const std::lock_guard<std::mutex> lock(mutex);
        failure = e;
        finished = true;
        finished_cv.notify_all();
      });
      struct Joiner {  // never leave the flights running (std::terminate)
        std::thread& t;
        std::atomic<bool>& stop;
        RunQueue& queue;
        ~Joiner() {
          stop = true;
          queue.cancel();
          if (t.joinable()) t.join();
        }
      } joiner{flyer, stop, queue};
      std::exception_ptr progress_failure;  // the callback's: reported like a failed flight
      bool reported_finished = false, first = true;
      std::uint64_t shown = 0, flown_before = 0;
      for (;;) {
        bool fin = false, failed = progress_failure != nullptr;
        {
          const std::lock_guard<std::mutex> lock(mutex);
          fin = finished;
          failed = failed || (finished && failure);
        }
        const bool interrupted = options.cancel && options.cancel->load();
        const std::uint64_t flown_now = flown.load();
        // {runs flown, ranks finished, ranks failed, ranks interrupted, runs wanted by rank 0, 1, ...}
        std::vector<std::uint64_t> mine(4 + static_cast<std::size_t>(size), 0);
        mine[0] = flown_now;
        mine[1] = fin ? 1 : 0;
        mine[2] = failed ? 1 : 0;
        mine[3] = interrupted ? 1 : 0;
        if (cursor < to_fly && !stop) {
          mine[4 + static_cast<std::size_t>(rank)] =
              runs_wanted(first ? static_cast<std::size_t>(threads) : queue.waiting(), queue.queued(),
                          static_cast<std::size_t>(flown_now - flown_before));
        }
        flown_before = flown_now;
        first = false;
        const std::vector<std::uint64_t> all = group.sum(mine);
        reported_finished = fin;
        if (all[2] > 0 || all[3] > 0) {
          stop = true;
          queue.cancel();
        } else {
          std::size_t from = cursor;
          const std::vector<std::size_t> given =
              hand_out(std::vector<std::uint64_t>(all.begin() + 4, all.end()), cursor, to_fly);
          for (int q = 0; q < rank; ++q) from += given[static_cast<std::size_t>(q)];
          const auto begin = todo.begin() + static_cast<std::ptrdiff_t>(from);
          queue.push(std::vector<std::size_t>(begin, begin + static_cast<std::ptrdiff_t>(given[rank])));
          if (cursor == to_fly) queue.close();
        }
        st.flown = static_cast<std::size_t>(all[0]);
        const bool everyone = all[1] == static_cast<std::uint64_t>(size);
        if (rank == 0 && options.progress && !progress_failure && (all[0] != shown || everyone)) {
          shown = all[0];
          const Progress pr = progress_now();
          try {
            options.progress(pr);
          } catch (...) {
            progress_failure = std::current_exception();
            stop = true;
          }
        }
        if (everyone) break;
        // Rounds: every 20 ms while runs are handed out; then every 100 ms
        // (progress only); every 2 ms once this rank is done, so that the
        // round in which the last rank reports completes at once.
        const auto period = std::chrono::milliseconds(reported_finished ? 2 : cursor < to_fly ? 20 : 100);
        std::unique_lock<std::mutex> lock(mutex);
        finished_cv.wait_for(lock, period, [&] { return finished && !reported_finished; });
      }
      flyer.join();
      // 5. A failure of any rank's flights (its partial file) ends every rank.
      group.run_phase([&] {
        if (failure) std::rethrow_exception(failure);
        if (progress_failure) std::rethrow_exception(progress_failure);
      });
    }
    st.seconds = elapsed();
  }

  // 6. Rank 0 merges, writes the final files and removes the partial files.
  st.complete = st.resumed + st.flown == st.total;
  group.run_phase([&] {
    if (rank != 0) return;
    if (size == 1) {
      st.records = std::move(earlier);
      for (RunRecord& r : flown_here) st.records.push_back(std::move(r));
      sort_by_index(st.records);
    } else {
      st.records = read_partials(c, dir);
      if (st.records.size() < st.resumed + st.flown) {
        throw std::runtime_error(dir.string() + ": " + std::to_string(st.resumed + st.flown - st.records.size()) +
                                 " finished runs are missing from the partial files; the output directory must be "
                                 "on a file system shared by every rank");
      }
    }
    if (!st.complete) return;
    st.summary = campaign_summary(c, st.records);
    write_atomically(results, results_text(c, st.records));
    write_atomically(summary, st.summary.dump(2) + "\n");
    for (const fs::path& f : partial_files(dir)) {
      std::error_code ec;
      fs::remove(f, ec);
    }
  });
  return st;
}

}  // namespace hamr::campaign
