#include "hamr/campaign/campaign_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

CampaignStatus run_campaign(const Campaign& c, const fs::path& dir, const RunOptions& options) {
  using clock = std::chrono::steady_clock;
  fs::create_directories(dir);
  const fs::path partial = dir / "results.partial.csv";
  const fs::path results = dir / "results.csv";
  const fs::path summary = dir / "summary.json";

  CampaignStatus st;
  st.total = c.plan.size();
  st.records = read_partial(c, partial);
  st.resumed = st.records.size();
  std::vector<char> done(st.total, 0);
  for (const RunRecord& r : st.records) done[r.index] = 1;
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < st.total; ++i) {
    if (!done[i]) todo.push_back(i);
  }

  if (!todo.empty()) {
    // Stale final files would disagree with the partial file: remove them.
    std::error_code ec;
    fs::remove(results, ec);
    fs::remove(summary, ec);
    // Rewrite the partial file with the accepted lines only (drops a cut-off
    // tail), then append one flushed line per finished run.
    std::string text = partial_header(c) + "\n" + csv_header(c.plan.rotor_count) + "\n";
    for (const RunRecord& r : st.records) text += csv_line(r) + "\n";
    write_atomically(partial, text);
    std::FILE* out = std::fopen(partial.string().c_str(), "ab");
    if (!out) throw std::runtime_error("cannot append to " + partial.string());
    struct Closer {
      std::FILE* f;
      ~Closer() { std::fclose(f); }
    } closer{out};

    const std::size_t to_fly = options.max_runs ? std::min(options.max_runs, todo.size()) : todo.size();
    const auto t0 = clock::now();
    ExecuteOptions eo;
    eo.threads = options.threads;
    eo.max_runs = options.max_runs;
    eo.flight = options.flight;
    eo.cancel = options.cancel;
    execute(c, todo, eo, [&](RunRecord&& r) {
      const std::string line = csv_line(r) + "\n";
      if (std::fputs(line.c_str(), out) < 0 || std::fflush(out) != 0) {
        throw std::runtime_error("cannot append to " + partial.string());
      }
      st.records.push_back(std::move(r));
      ++st.flown;
      if (options.progress) {
        Progress pr;
        pr.finished = st.records.size();
        pr.total = st.total;
        pr.resumed = st.resumed;
        pr.to_fly = to_fly;
        pr.flown = st.flown;
        pr.elapsed = std::chrono::duration<double>(clock::now() - t0).count();
        pr.last = &st.records.back();
        options.progress(pr);
      }
    });
    st.seconds = std::chrono::duration<double>(clock::now() - t0).count();
  }

  std::sort(st.records.begin(), st.records.end(), [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  st.complete = st.records.size() == st.total;
  if (st.complete) {
    st.summary = campaign_summary(c, st.records);
    write_atomically(results, results_text(c, st.records));
    write_atomically(summary, st.summary.dump(2) + "\n");
    std::error_code ec;
    fs::remove(partial, ec);
  }
  return st;
}

}  // namespace hamr::campaign
