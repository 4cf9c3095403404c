#include "hamr/campaign/partial_store.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "hamr/campaign/campaign_page.hpp"
#include "hamr/campaign/results_csv.hpp"
#include "hamr/core/atomic_output.hpp"
#include "hamr/core/error.hpp"
#include "hamr/core/input_file.hpp"
#include "hamr/core/input_limits.hpp"
#include "os_reason.hpp"

namespace hamr::campaign {
namespace {

using detail::os_reason;

namespace fs = std::filesystem;

constexpr const char* kPartialTag = "# hamr campaign partial results";
constexpr const char* kRowChecksumColumn = "row_checksum";

/// A partial file, results.csv or summary.json of a campaign directory,
/// through the input gate (hamr::read_input_file: regular files only, never
/// blocking, at most limits::kCampaignFile).
std::string read_whole_file(const fs::path& p) { return read_input_file(p.string(), limits::kCampaignFile); }

/// The first two lines of a partial file tell whose it is: at most this much
/// of it is read for that.
constexpr std::size_t kPartialHead = 64 * 1024;

/// The complete lines of `text` (whatever follows the last newline was cut off).
std::vector<std::string> complete_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1) {
    lines.push_back(text.substr(start, nl - start));
  }
  return lines;
}

/// The record's plan echo is the plan's run of the same index.
bool matches_plan(const Campaign& c, const RunRecord& r) {
  return r.index < c.plan.size() && r.parameters() == run_parameters(c.plan, r.index);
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

/// The entry exists (as whatever it is, links not followed).
bool entry_exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

bool is_regular(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(fs::symlink_status(p, ec));
}

std::string line_element(std::size_t line) { return "line " + std::to_string(line); }

}  // namespace

PartialStore::PartialStore(const Campaign& c, fs::path dir) : c_(c), dir_(std::move(dir)) {}

fs::path PartialStore::partial_file(int rank, int size) const {
  return size == 1 ? dir_ / "results.partial.csv" : dir_ / ("results.partial." + std::to_string(rank) + ".csv");
}

std::vector<fs::path> PartialStore::partial_files() const {
  std::vector<fs::path> out;
  std::error_code ec;
  fs::directory_iterator it(dir_, ec);
  if (ec && entry_exists(dir_)) throw std::runtime_error(dir_.string() + ": cannot list: " + ec.message());
  for (const auto& e : it) {
    // Regular files only: anything else of that name is not ours (and never followed).
    if (is_partial_name(e.path().filename().string()) && is_regular(e.path())) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string PartialStore::tag() const {
  return std::string(kPartialTag) + "; fingerprint " + c_.fingerprint + "; runs " + std::to_string(c_.plan.size());
}

std::string PartialStore::row_header() const { return csv_header(c_.plan.rotor_count) + "," + kRowChecksumColumn; }

std::string PartialStore::row_checksum(const std::string& line) const {
  return fnv1a64_hex(c_.fingerprint + "\n" + line);
}

std::string PartialStore::row(const RunRecord& r) const {
  const std::string line = csv_line(r);
  return line + "," + row_checksum(line);
}

std::optional<ForeignFile> PartialStore::foreign_partial(const fs::path& file, const std::string& first,
                                                         const std::optional<std::string>& second) const {
  const std::string ours = "fingerprint " + c_.fingerprint + ", runs " + std::to_string(c_.plan.size());
  if (first != tag()) {
    const std::string head = std::string(kPartialTag) + "; ";
    // The header is part of the fingerprint: a file of other columns is told apart first.
    if (first.rfind(head, 0) == 0 && second && *second != row_header() && second->rfind("index,", 0) == 0) {
      return ForeignFile{file, "line 2",
                         "has other results columns than this hamr writes (an earlier hamr, or another airframe), "
                         "so its rows cannot be read"};
    }
    if (first.rfind(head, 0) == 0) {
      return ForeignFile{file, "line 1",
                         "holds partial results of another campaign (" + first.substr(head.size()) +
                             "; this campaign has " + ours + ")"};
    }
    return ForeignFile{file, "line 1", "is not a hamr campaign partial results file"};
  }
  if (second && *second != row_header()) {
    if (*second == csv_header(c_.plan.rotor_count)) {
      return ForeignFile{file, "line 2",
                         "was written by an earlier hamr without row checksums, so its rows cannot be verified"};
    }
    return ForeignFile{file, "line 2", "is not the header of this campaign's partial results"};
  }
  return std::nullopt;
}

std::vector<ForeignFile> PartialStore::foreign_files() const {
  std::vector<ForeignFile> out;
  const fs::path summary = summary_file(), results = results_file();
  if (entry_exists(summary)) {
    std::optional<std::string> problem;
    std::string element = "file";
    if (!is_regular(summary)) {
      problem = "is not a regular file";
    } else {
      const nlohmann::json j = nlohmann::json::parse(read_whole_file(summary), nullptr, false);
      if (j.is_discarded() || !j.is_object() || !j.contains("fingerprint") || !j["fingerprint"].is_string()) {
        problem = "is not the summary of a hamr campaign";
      } else if (j["fingerprint"] != c_.fingerprint) {
        element = "fingerprint";
        problem = "holds the finished results of another campaign (fingerprint " + j["fingerprint"].get<std::string>() +
                  "; this campaign has fingerprint " + c_.fingerprint + ")";
      }
    }
    if (problem) {
      out.push_back({summary, element, *problem});
      if (entry_exists(results)) out.push_back({results, "file", "goes with " + summary.string()});
      if (entry_exists(page_file())) out.push_back({page_file(), "file", "goes with " + summary.string()});
    }
  } else if (entry_exists(results)) {
    out.push_back({results, "file",
                   "holds finished results without a summary.json, so they are not known to be "
                   "this campaign's"});
  }
  for (const fs::path& file : partial_files()) {
    std::istringstream in(read_input_head(file.string(), limits::kCampaignFile, kPartialHead));
    std::string first, second;
    if (!std::getline(in, first)) continue;  // empty: nothing to lose
    const bool has_second = static_cast<bool>(std::getline(in, second));
    if (auto f = foreign_partial(file, first, has_second ? std::optional<std::string>(second) : std::nullopt)) {
      out.push_back(std::move(*f));
    }
  }
  return out;
}

InputError PartialStore::refusal(const ForeignFile& f) const {
  return InputError(
      f.file.string(), f.element,
      f.problem + ": run with --force to replace it, or choose another output directory than " + dir_.string());
}

void PartialStore::remove_file(const fs::path& file) {
  if (::unlink(file.c_str()) != 0 && errno != ENOENT) {
    throw std::runtime_error(file.string() + ": cannot remove: " + os_reason(errno));
  }
}

std::vector<PartialStore::Row> PartialStore::read_rows(const fs::path& file) const {
  std::vector<Row> out;
  if (!entry_exists(file)) return out;
  if (!is_regular(file)) throw InputError(file.string(), "file", "is not a regular file");
  const std::vector<std::string> lines = complete_lines(read_whole_file(file));
  if (lines.empty()) return out;  // not even a tag line: nothing was finished
  if (auto f =
          foreign_partial(file, lines[0], lines.size() > 1 ? std::optional<std::string>(lines[1]) : std::nullopt)) {
    throw refusal(*f);
  }
  std::vector<std::size_t> at(c_.plan.size(), SIZE_MAX);  // run index -> its row in out
  for (std::size_t k = 2; k < lines.size(); ++k) {
    const std::string& line = lines[k];
    const std::size_t comma = line.rfind(',');
    const std::string csv = comma == std::string::npos ? std::string() : line.substr(0, comma);
    if (comma == std::string::npos || line.compare(comma + 1, std::string::npos, row_checksum(csv)) != 0) {
      throw InputError(file.string(), line_element(k + 1),
                       "the row's checksum does not match its content: the line was edited or damaged; delete it to "
                       "fly its run again");
    }
    std::optional<RunRecord> r = parse_csv_line(csv, c_.plan.rotor_count);
    if (!r || !matches_plan(c_, *r)) {
      throw InputError(file.string(), line_element(k + 1),
                       "is not a run of this campaign's plan; delete it to fly its run again");
    }
    if (at[r->index] != SIZE_MAX) {
      const Row& first = out[at[r->index]];
      if (csv_line(first.record) == csv) continue;  // the same row again: counts once
      throw InputError(file.string(), line_element(k + 1),
                       "run " + std::to_string(r->index) + " differs from its row in " + line_element(first.line) +
                           "; delete the wrong one");
    }
    at[r->index] = out.size();
    out.push_back({std::move(*r), k + 1});
  }
  return out;
}

std::vector<RunRecord> PartialStore::read(const fs::path& file) const {
  std::vector<RunRecord> out;
  for (Row& row : read_rows(file)) out.push_back(std::move(row.record));
  return out;
}

std::vector<RunRecord> PartialStore::merge(std::vector<RunRecord> runs) {
  std::stable_sort(runs.begin(), runs.end(), [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  runs.erase(
      std::unique(runs.begin(), runs.end(), [](const RunRecord& a, const RunRecord& b) { return a.index == b.index; }),
      runs.end());
  return runs;
}

std::vector<RunRecord> PartialStore::read_all() const {
  struct Found {
    Row row;
    std::size_t file;
  };
  const std::vector<fs::path> files = partial_files();
  std::vector<Found> all;
  for (std::size_t f = 0; f < files.size(); ++f) {
    for (Row& row : read_rows(files[f])) all.push_back({std::move(row), f});
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const Found& a, const Found& b) { return a.row.record.index < b.row.record.index; });
  std::vector<RunRecord> out;
  std::size_t kept = 0;  // all[kept]: the row of out.back()
  for (std::size_t k = 0; k < all.size(); ++k) {
    Found& x = all[k];
    if (!out.empty() && out.back().index == x.row.record.index) {
      if (csv_line(out.back()) != csv_line(x.row.record)) {
        throw InputError(files[x.file].string(), line_element(x.row.line),
                         "run " + std::to_string(x.row.record.index) + " differs from its row in " +
                             files[all[kept].file].string() + " " + line_element(all[kept].row.line) +
                             "; delete the wrong one");
      }
      continue;  // the same row in two files (a kill between rewrite and removal): counts once
    }
    kept = k;
    out.push_back(std::move(x.row.record));
  }
  return out;
}

void PartialStore::rewrite(const fs::path& file, const std::vector<RunRecord>& runs) const {
  std::string text = tag() + "\n" + row_header() + "\n";
  for (const RunRecord& r : runs) text += row(r) + "\n";
  AtomicOutput out(dir_);
  out.write(file.filename(), text);
  out.commit();
}

void PartialStore::remove_partials_except(const fs::path& keep) const {
  for (const fs::path& f : partial_files()) {
    if (f != keep) remove_file(f);
  }
}

void PartialStore::complete(const std::vector<RunRecord>& runs, const CampaignSummary& summary) const {
  std::string text = csv_header(c_.plan.rotor_count) + "\n";
  for (const RunRecord& r : runs) text += csv_line(r) + "\n";
  AtomicOutput out(dir_);
  out.write(results_file().filename(), text);
  out.write(summary_file().filename(), summary_document(c_, summary, runs).dump(2) + "\n");
  out.write(page_file().filename(), campaign_page(c_, runs, summary));
  out.commit();
  for (const fs::path& f : partial_files()) {
    std::error_code ec;
    fs::remove(f, ec);  // the results are complete: a partial file left behind is resumed from harmlessly
  }
}

PartialStore::Appender::Appender(const PartialStore& store, const fs::path& file)
    : store_(store), file_(file), fd_(::open(file.c_str(), O_WRONLY | O_APPEND | O_NOFOLLOW | O_CLOEXEC)) {
  if (fd_ < 0) throw std::runtime_error(file_.string() + ": cannot append: " + os_reason(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw std::runtime_error(file_.string() + ": cannot append: not a regular file");
  }
}

PartialStore::Appender::~Appender() {
  if (fd_ >= 0) ::close(fd_);
}

void PartialStore::Appender::append(const RunRecord& r) {
  const std::string line = store_.row(r) + "\n";
  const char* p = line.data();
  std::size_t left = line.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(file_.string() + ": cannot append: " + os_reason(n < 0 ? errno : EIO));
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

}  // namespace hamr::campaign
