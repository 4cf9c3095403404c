#include "hamr/campaign/campaign_driver.hpp"

#include <chrono>

namespace hamr::campaign {

Progress progress_of(const DriveOptions& options, std::size_t to_fly, std::size_t flown, double elapsed) {
  Progress p;
  p.finished = options.resumed + flown;
  p.total = options.total;
  p.resumed = options.resumed;
  p.to_fly = to_fly;
  p.flown = flown;
  p.elapsed = elapsed;
  return p;
}

DriveResult fly_alone(const Campaign& c, const std::vector<std::size_t>& todo, const DriveOptions& options,
                      const RunSink& on_finished) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
  ExecuteOptions eo;
  eo.threads = options.threads;
  eo.flight = options.flight;
  eo.cancel = options.cancel;
  DriveResult result;
  execute(c, todo, eo, [&](RunRecord&& r) {
    on_finished(r);
    result.records.push_back(std::move(r));
    ++result.flown;
    if (options.progress) {
      Progress p = progress_of(options, todo.size(), result.flown, elapsed());
      p.last = &result.records.back();
      options.progress(p);
    }
  });
  result.seconds = elapsed();
  return result;
}

}  // namespace hamr::campaign
