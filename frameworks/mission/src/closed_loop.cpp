#include "hamr/mission/closed_loop.hpp"

#include <algorithm>
#include <stdexcept>

namespace hamr::mission {

LoopComponent* ClosedLoop::find(const std::string& role) const {
  for (const auto& c : components) {
    if (role == c->role()) return c.get();
  }
  return nullptr;
}

void ClosedLoop::replace(std::unique_ptr<LoopComponent> replacement) {
  LoopComponent* old = find(replacement->role());
  if (!old)
    throw std::invalid_argument(std::string("ClosedLoop::replace: no component of role ") + replacement->role());
  for (auto* order : {&sample_order, &advance_order})
    std::replace(order->begin(), order->end(), old, replacement.get());
  for (auto& c : components) {
    if (c.get() == old) c = std::move(replacement);
  }
}

void run_closed_loop(ClosedLoop& loop, LoopSignals& s, int steps) {
  for (const auto& c : loop.components) c->start(s);
  for (int k = 0; k < steps && !s.stop; ++k) {
    s.k = k;
    s.t = k * s.dt;
    for (LoopComponent* c : loop.sample_order) {
      c->sample(s);
      if (s.stop) break;
    }
    if (s.stop) break;
    for (LoopComponent* c : loop.advance_order) {
      c->advance(s);
      if (s.stop) break;
    }
  }
  for (const auto& c : loop.components) c->finish(s);
}

}  // namespace hamr::mission
