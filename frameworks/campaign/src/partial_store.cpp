#include "hamr/campaign/partial_store.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hamr/core/error.hpp"

namespace hamr::campaign {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPartialTag = "# hamr campaign partial results";

std::string read_whole_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Writes `text` to `path` via a temporary file renamed into place.
void write_file_atomically(const fs::path& path, const std::string& text) {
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

/// Whether `name` is a partial file's: results.partial.csv or results.partial.R.csv.
bool is_partial_name(const std::string& name) {
  const std::string head = "results.partial", tail = ".csv";
  if (name.size() < head.size() + tail.size() || name.rfind(head, 0) != 0 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0) {
    return false;
  }
  const std::string middle = name.substr(head.size(), name.size() - head.size() - tail.size());
  const bool numbered = middle.size() >= 2 && middle[0] == '.' &&
                        std::all_of(middle.begin() + 1, middle.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  return middle.empty() || numbered;
}

}  // namespace

PartialStore::PartialStore(const Campaign& c, fs::path dir) : c_(c), dir_(std::move(dir)) {}

fs::path PartialStore::partial_file(int rank, int size) const {
  return size == 1 ? dir_ / "results.partial.csv" : dir_ / ("results.partial." + std::to_string(rank) + ".csv");
}

std::vector<fs::path> PartialStore::partial_files() const {
  std::vector<fs::path> out;
  std::error_code ec;
  fs::directory_iterator it(dir_, ec);
  if (ec && fs::exists(dir_)) throw std::runtime_error("cannot list " + dir_.string() + ": " + ec.message());
  for (const auto& e : it) {
    if (is_partial_name(e.path().filename().string())) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string PartialStore::tag() const {
  return std::string(kPartialTag) + "; fingerprint " + c_.fingerprint + "; runs " + std::to_string(c_.plan.size());
}

std::string PartialStore::row(const RunRecord& r) const { return csv_line(r); }

std::vector<RunRecord> PartialStore::read(const fs::path& file) const {
  std::vector<RunRecord> out;
  if (!fs::exists(file)) return out;
  const std::string text = read_whole_file(file);
  // Complete lines only: whatever follows the last newline was cut off.
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1) {
    lines.push_back(text.substr(start, nl - start));
  }
  if (lines.empty()) return out;  // not even a header line: nothing was finished
  if (lines[0] != tag()) {
    if (lines[0].rfind(kPartialTag, 0) == 0) {
      throw InputError(file.string(), "line 1",
                       "holds results of another campaign (" + lines[0].substr(std::string(kPartialTag).size() + 2) +
                           "; this one has fingerprint " + c_.fingerprint + ", runs " + std::to_string(c_.plan.size()) +
                           "): delete it or choose another output directory");
    }
    throw InputError(file.string(), "line 1", "is not a hamr campaign partial results file");
  }
  if (lines.size() < 2) return out;
  if (lines[1] != csv_header(c_.plan.rotor_count)) {
    throw InputError(file.string(), "line 2", "is not the CSV header of this campaign");
  }
  std::vector<char> seen(c_.plan.size(), 0);
  for (std::size_t k = 2; k < lines.size(); ++k) {
    auto r = parse_csv_line(lines[k], c_.plan.rotor_count);
    if (!r || !matches_plan(c_, *r) || seen[r->index]) continue;  // damaged or repeated: fly it again
    seen[r->index] = 1;
    out.push_back(std::move(*r));
  }
  return out;
}

std::vector<RunRecord> PartialStore::merge(std::vector<RunRecord> runs) {
  std::stable_sort(runs.begin(), runs.end(), [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  runs.erase(std::unique(runs.begin(), runs.end(), [](const RunRecord& a, const RunRecord& b) { return a.index == b.index; }),
             runs.end());
  return runs;
}

std::vector<RunRecord> PartialStore::read_all() const {
  std::vector<RunRecord> all;
  for (const fs::path& file : partial_files()) {
    for (RunRecord& r : read(file)) all.push_back(std::move(r));
  }
  return merge(std::move(all));
}

void PartialStore::rewrite(const fs::path& file, const std::vector<RunRecord>& runs) const {
  std::string text = tag() + "\n" + csv_header(c_.plan.rotor_count) + "\n";
  for (const RunRecord& r : runs) text += row(r) + "\n";
  write_file_atomically(file, text);
}

void PartialStore::remove_partials_except(const fs::path& keep) const {
  for (const fs::path& f : partial_files()) {
    if (f != keep) fs::remove(f);
  }
}

void PartialStore::complete(const std::vector<RunRecord>& runs, const nlohmann::json& summary) const {
  std::string text = csv_header(c_.plan.rotor_count) + "\n";
  for (const RunRecord& r : runs) text += csv_line(r) + "\n";
  write_file_atomically(results_file(), text);
  write_file_atomically(summary_file(), summary.dump(2) + "\n");
  for (const fs::path& f : partial_files()) {
    std::error_code ec;
    fs::remove(f, ec);
  }
}

PartialStore::Appender::Appender(const PartialStore& store, const fs::path& file)
    : store_(store), file_(file), out_(std::fopen(file.string().c_str(), "ab")) {
  if (!out_) throw std::runtime_error("cannot append to " + file_.string());
}

PartialStore::Appender::~Appender() {
  if (out_) std::fclose(out_);
}

void PartialStore::Appender::append(const RunRecord& r) {
  const std::string line = store_.row(r) + "\n";
  if (std::fputs(line.c_str(), out_) < 0 || std::fflush(out_) != 0) {
    throw std::runtime_error("cannot append to " + file_.string());
  }
}

}  // namespace hamr::campaign
