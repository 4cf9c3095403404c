#pragma once
/// @file group_scheduler.hpp
/// Flying a campaign's missing runs with the other ranks of a group (an MPI
/// job), sharing them on demand (work_sharing.hpp): the flights run on a
/// thread of their own and pull from a RunQueue; the calling thread
/// exchanges with the other ranks, in rounds, a few counters:
///   {runs flown, ranks finished, ranks failed, ranks interrupted,
///    runs wanted by rank 0, 1, ...}
/// (RankExchange::sum), queues its part of hand_out() of the runs wanted,
/// and stops every rank's flights as soon as one rank failed or was
/// interrupted. Rounds: every 20 ms while runs are left to hand out, every
/// 100 ms after (progress only), every 2 ms once this rank is done, so that
/// the round in which the last rank reports completes at once. Rank 0 reports
/// the progress of the whole group. Every rank sees the same sums, so every
/// rank leaves the loop in the same round.
///
/// The scheduler never throws while the group is flying (a rank that threw
/// would leave the others waiting in the next round): what stopped this rank
/// is returned (DriveResult::failure) for the caller to raise collectively
/// (ProcessGroup::run_phase).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "hamr/campaign/campaign.hpp"
#include "hamr/campaign/campaign_driver.hpp"

namespace hamr::campaign {

/// The one collective the scheduler needs: the element-wise sum over the
/// ranks of equally long vectors, called by every rank in the same rounds
/// (ProcessGroup::sum; tests use a stand-in of threads).
struct RankExchange {
  int rank = 0, size = 1;
  std::function<std::vector<std::uint64_t>(const std::vector<std::uint64_t>&)> sum;
};

/// Flies `todo` (the same list on every rank) with the group: every run of
/// it is flown by exactly one rank unless a rank fails or is interrupted
/// (options.cancel on any rank stops all). Records go to on_finished from
/// the flight thread (serialised); none is kept (DriveResult::records
/// empty). `flown` counts every rank's runs; `failure` is this rank's (an
/// exception of its flights, of on_finished or, on rank 0, of
/// options.progress). Collective: every rank calls it with the same `todo`.
DriveResult fly_group(const Campaign& c, const std::vector<std::size_t>& todo, const RankExchange& group,
                      const DriveOptions& options, const RunSink& on_finished);

}  // namespace hamr::campaign
