#pragma once
/// @file campaign_page.hpp
/// index.html of a finished `hamr campaign`: an offline page
/// (hamr/core/html_page.hpp: no script, no network) beside results.csv and
/// summary.json, written with them (PartialStore::complete): the headline
/// counts, the confusion matrix prediction x outcome, the counts per case,
/// the disagreements by cause (disagreement.hpp), the detection block, and
/// the grid of fault sets (rows, with the compiler's prediction and ACAI) x
/// cases (columns), each cell coloured by the outcome of its runs:
///   kept                 kept control, predicted controllable
///   lost                 lost control, predicted uncontrollable
///   kept-uncontrollable, blind, delay, policy, recovery, unexplained
///                        a disagreement, by its cause
///   error                a run threw
/// A cell of several runs (fault times, delays, R^0 samples, settings) takes
/// the most frequent disagreement or error among them (an agreeing class
/// when all agree) and gives every count in its title. Names from the
/// campaign and mission files reach the page only through html_text
/// (hamr/core/escape.hpp).

#include <string>
#include <vector>

#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/campaign_summary.hpp"
#include "hamr/campaign/results.hpp"

namespace hamr::campaign {

/// The grid's class of a disagreement cause (to_string(DisagreementCause)):
/// "kept-uncontrollable", "blind", "delay", "policy", "recovery" or
/// "unexplained" (also for a name that is no cause).
const char* cause_class(const std::string& cause);

/// The class (and legend entry) of one finished run in the grid: "kept",
/// "lost", "error" or the class of its disagreement cause `cause`
/// (to_string(DisagreementCause), empty when it agrees).
const char* grid_class(const RunRecord& r, const std::string& cause);

/// The page of the complete campaign: `records` sorted by index, `summary`
/// their summary (summarize()).
std::string campaign_page(const Campaign& c, const std::vector<RunRecord>& records, const CampaignSummary& summary);

}  // namespace hamr::campaign
