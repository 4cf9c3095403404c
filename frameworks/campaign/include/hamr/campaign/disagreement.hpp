#pragma once
/// @file disagreement.hpp
/// Why a run's outcome disagrees with the compiler's prediction. The
/// prediction is a static statement about the hover point after the fault
/// (are the remaining rotors controllable at rated thrust?); a flight adds
/// the fault detection delay, the transient and the allocation policy. Each
/// disagreeing run is attributed, from its own record and the campaign's
/// other runs of the same fault set, fault time, effectiveness and R^0
/// sample, to the first cause that applies:
///
///  1. KeptWhenUncontrollable: predicted uncontrollable, kept control to t_f
///     (the flight never needed the lost authority, or a partial fault).
///  2. BlindInterval: lost control before the FDD report (or with no report):
///     the allocator still commanded the failed rotors.
///  3. DetectionDelay: lost after the report, and the same case kept control
///     in this campaign with a shorter detection delay.
///  4. AllocationPolicy: the same case lost with every delay up to this one,
///     and another case kept control with this delay or a shorter one: the
///     policy's weights, not the geometry, lost it (with the delay as a
///     possible second cause when the other case kept control only with a
///     shorter delay).
///  5. FailedRecovery: lost after the FDD report, and no shorter delay and
///     no other case kept control in this campaign: the recovery after the
///     blind interval failed (the transient from the faulty attitude, with
///     the allocator already reconfigured, left the remaining rotors'
///     authority; fly shorter delays or other cases to separate the causes).
///  6. Unexplained: lost control without a fault (a lead for a bug).
/// The attribution depends only on the set of records, not on their order.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hamr/campaign/results.hpp"

namespace hamr::campaign {

enum class DisagreementCause {
  KeptWhenUncontrollable,
  BlindInterval,
  DetectionDelay,
  AllocationPolicy,
  FailedRecovery,
  Unexplained
};
/// Every cause, in the order above (the order of summary.json's counts).
inline constexpr DisagreementCause kDisagreementCauses[] = {
    DisagreementCause::KeptWhenUncontrollable, DisagreementCause::BlindInterval,  DisagreementCause::DetectionDelay,
    DisagreementCause::AllocationPolicy,       DisagreementCause::FailedRecovery, DisagreementCause::Unexplained};
const char* to_string(DisagreementCause c);

struct Explanation {
  DisagreementCause cause = DisagreementCause::Unexplained;
  std::string detail;  ///< one sentence with the numbers behind the attribution
};

/// Attributes every disagreeing run of `records` (no entry for agreeing runs
/// and errors); keyed by run index.
std::map<std::size_t, Explanation> explain_disagreements(const std::vector<RunRecord>& records);

}  // namespace hamr::campaign
