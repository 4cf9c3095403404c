#include "hamr/campaign/campaign_page.hpp"

#include <array>
#include <cstdio>
#include <map>

#include "hamr/campaign/disagreement.hpp"
#include "hamr/core/escape.hpp"
#include "hamr/core/html_page.hpp"

namespace hamr::campaign {
namespace {

/// The grid's classes, in the order of the legend and of the tie break.
struct GridClass {
  const char* name;
  const char* legend;
};
constexpr GridClass kClasses[] = {
    {"kept", "kept control (predicted controllable)"},
    {"lost", "lost control (predicted uncontrollable)"},
    {"kept-uncontrollable", "kept control although predicted uncontrollable"},
    {"blind", "lost in the blind interval (before the FDD report)"},
    {"delay", "lost; kept with a shorter detection delay"},
    {"policy", "lost; another case kept control (allocation policy)"},
    {"recovery", "lost after the FDD report: failed recovery"},
    {"unexplained", "lost without a fault (unexplained)"},
    {"error", "error"},
};
constexpr std::size_t kClassCount = std::size(kClasses);

std::size_t class_index(const char* name) {
  for (std::size_t k = 0; k < kClassCount; ++k) {
    if (std::string_view(kClasses[k].name) == name) return k;
  }
  return kClassCount - 1;
}

std::string count(std::size_t v) { return std::to_string(v); }

std::string number(double v, const char* format = "%.3g") {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string seconds(const std::optional<double>& v) { return v ? number(*v) + " s" : "-"; }

std::string fault_set_text(RotorSet s) { return s == 0 ? "none (fault-free)" : hamr::to_string(s); }

/// The rows kept/lost/error of a confusion matrix (controllable, uncontrollable).
std::string matrix_table(const ConfusionMatrix& m) {
  std::vector<std::vector<std::string>> rows;
  const char* names[2] = {"controllable", "uncontrollable"};
  for (std::size_t i = 0; i < 2; ++i) {
    rows.push_back({names[i], count(m.counts[i][0]), count(m.counts[i][1]), count(m.counts[i][2])});
  }
  return html::table({"prediction \\ outcome", "kept control", "lost control", "error"}, rows);
}

}  // namespace

const char* cause_class(const std::string& cause) {
  static const std::map<std::string, const char*> by_cause = {
      {to_string(DisagreementCause::KeptWhenUncontrollable), "kept-uncontrollable"},
      {to_string(DisagreementCause::BlindInterval), "blind"},
      {to_string(DisagreementCause::DetectionDelay), "delay"},
      {to_string(DisagreementCause::AllocationPolicy), "policy"},
      {to_string(DisagreementCause::FailedRecovery), "recovery"},
      {to_string(DisagreementCause::Unexplained), "unexplained"}};
  const auto it = by_cause.find(cause);
  return it == by_cause.end() ? "unexplained" : it->second;
}

const char* grid_class(const RunRecord& r, const std::string& cause) {
  if (r.outcome == Outcome::Error) return "error";
  if (r.agrees()) return r.outcome == Outcome::KeptControl ? "kept" : "lost";
  return cause_class(cause);
}

std::string campaign_page(const Campaign& c, const std::vector<RunRecord>& records, const CampaignSummary& summary) {
  const RunPlan& p = c.plan;
  std::string body = "<p>Campaign file " + html_text(c.config.file) + ", mission " + html_text(c.model.config.file) +
                     ", airframe " + html_text(c.model.airframe.airframe.name) + " (" + std::to_string(p.rotor_count) +
                     " rotors), " + std::to_string(p.size()) + " runs, fingerprint " + html_text(c.fingerprint) +
                     ".</p>\n<p>Files: " + html::link("results.csv", "results.csv") + " (one row per run), " +
                     html::link("summary.json", "summary.json") + " (this page's numbers).</p>\n";
  const ConfusionMatrix& all = summary.matrix.all;
  body += "<p>" + count(all.total()) + " runs: " + count(all.kept_control()) + " kept control, " +
          count(all.lost_control()) + " lost control, " + count(all.errors()) + " errors; " + count(all.agreements()) +
          " agree with the compiler's prediction at rated thrust, " + count(all.disagreements()) + " disagree.</p>\n";

  body +=
      "<h2>Confusion matrix</h2>\n<p>Rows: the compiler's prediction at rated thrust; columns: the flight's "
      "outcome.</p>\n" +
      matrix_table(all);

  body += "<h2>Per case</h2>\n";
  {
    std::vector<std::vector<std::string>> rows;
    for (const auto& cc : p.cases) {  // in the campaign's order
      const auto m = summary.matrix.by_case.find(cc.name);
      if (m == summary.matrix.by_case.end()) continue;
      const auto& [yes, no] = m->second.counts;
      rows.push_back(
          {html_text(cc.name), count(yes[0]), count(yes[1]), count(no[0]), count(no[1]), count(m->second.errors())});
    }
    body += html::table(
        {"case", "controllable: kept", "controllable: lost", "uncontrollable: kept", "uncontrollable: lost", "errors"},
        rows);
  }

  body += "<h2>Disagreements by cause</h2>\n";
  {
    std::vector<std::vector<std::string>> rows;
    for (const DisagreementCause cause : kDisagreementCauses) {
      const std::string name = to_string(cause);
      rows.push_back({"<span class=\"" + std::string(cause_class(name)) + "\">" + html_text(name) + "</span>",
                      count(summary.count(cause))});
    }
    body += html::table({"cause", "runs"}, rows);
  }

  {
    const DetectionSummary& d = summary.detection.all;
    const DetectionSummary::Latency t = d.latency();
    body += "<h2>Detection</h2>\n" +
            html::table({"flown runs", "false alarms", "missed", "wrong rotor", "correct", "detection time min",
                         "median", "max"},
                        {{count(d.runs), count(d.false_alarms), count(d.missed), count(d.wrong_rotor), count(d.correct),
                          seconds(t.min), seconds(t.median), seconds(t.max)}});
  }

  // The grid: fault sets x cases.
  std::map<RotorSet, std::size_t> row_of;
  for (std::size_t f = 0; f < p.fault_sets.size(); ++f) row_of.emplace(p.fault_sets[f], f);
  std::map<std::string, std::size_t> column_of;
  for (std::size_t k = 0; k < p.cases.size(); ++k) column_of.emplace(p.cases[k].name, k);
  using Counts = std::array<std::size_t, kClassCount>;
  std::vector<std::vector<Counts>> cells(p.fault_sets.size(), std::vector<Counts>(p.cases.size(), Counts{}));
  for (std::size_t position = 0; position < records.size(); ++position) {
    const RunRecord& r = records[position];
    const auto row = row_of.find(r.fault_set);
    const auto column = column_of.find(r.case_name);
    if (row == row_of.end() || column == column_of.end()) continue;
    const Explanation* e = summary.explanation_of(position);
    ++cells[row->second][column->second][class_index(grid_class(r, e ? to_string(e->cause) : ""))];
  }
  body +=
      "<h2>Fault sets x cases</h2>\n<p>Each cell: the runs of one fault set under one case (kept control / "
      "runs), coloured by their outcome; the title of a cell gives every count.</p>\n<p class=\"legend\">";
  for (const GridClass& g : kClasses) body += "<span class=\"" + std::string(g.name) + "\">" + g.legend + "</span>";
  body += "</p>\n<table class=\"grid\">\n<tr><th class=\"name\">fault set</th><th>predicted</th><th>ACAI</th>";
  for (const auto& cc : p.cases) body += "<th>" + html_text(cc.name) + "</th>";
  body += "</tr>\n";
  for (std::size_t f = 0; f < p.fault_sets.size(); ++f) {
    const Prediction& q = p.predictions[f];
    body += "<tr><td class=\"name\">" + html_text(fault_set_text(p.fault_sets[f])) + "</td><td>" +
            (q.controllable ? "controllable" : "uncontrollable") + "</td><td>" + number(q.acai) + "</td>";
    for (std::size_t k = 0; k < p.cases.size(); ++k) {
      const Counts& n = cells[f][k];
      std::size_t runs = 0, shown = kClassCount;
      for (std::size_t j = 0; j < kClassCount; ++j) runs += n[j];
      // The most frequent disagreement or error (ties: the legend's order), else the agreeing class.
      for (std::size_t j = 2; j < kClassCount; ++j) {
        if (n[j] > 0 && (shown == kClassCount || n[j] > n[shown])) shown = j;
      }
      if (shown == kClassCount) shown = n[0] >= n[1] ? 0 : 1;
      if (runs == 0) {
        body += "<td>-</td>";
        continue;
      }
      std::string title;
      for (std::size_t j = 0; j < kClassCount; ++j) {
        if (n[j] > 0)
          title += (title.empty() ? "" : ", ") + std::string(kClasses[j].legend) + ": " + std::to_string(n[j]);
      }
      body += "<td class=\"" + std::string(kClasses[shown].name) + "\" title=\"" + html_text(title) + "\">" +
              std::to_string(n[0] + n[2]) + "/" + std::to_string(runs) + "</td>";
    }
    body += "</tr>\n";
  }
  body += "</table>\n";
  return html::document("hamr campaign: " + c.config.file, body);
}

}  // namespace hamr::campaign
