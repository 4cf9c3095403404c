#include "hamr/reliability/structure_function.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace hamr::reliability {
namespace {

// Rotor index of every bit of `relevant`, ascending: compact index k <-> rotor map[k].
int compact_map(RotorSet relevant, std::array<int, kMaxRotors + 1>& map) {
  int m = 0;
  for (RotorSet s = relevant; s != 0; s &= s - 1u) map[static_cast<std::size_t>(m++)] = std::countr_zero(s);
  return m;
}

RotorSet to_compact(RotorSet s, const std::array<int, kMaxRotors + 1>& map, int m) {
  RotorSet out = 0;
  for (int k = 0; k < m; ++k) {
    if (contains(s, map[static_cast<std::size_t>(k)])) out |= RotorSet{1} << k;
  }
  return out;
}

RotorSet from_compact(RotorSet c, const std::array<int, kMaxRotors + 1>& map) {
  RotorSet out = 0;
  for (; c != 0; c &= c - 1u) out |= RotorSet{1} << map[static_cast<std::size_t>(std::countr_zero(c))];
  return out;
}

void check_probabilities(std::span<const double> R, int n, const char* what) {
  if (R.size() != static_cast<std::size_t>(n)) {
    throw std::invalid_argument(std::string(what) + ": R has size " + std::to_string(R.size()) +
                                ", expected the rotor count " + std::to_string(n));
  }
  for (double r : R) {
    if (!(r >= 0.0 && r <= 1.0)) {
      throw std::invalid_argument(std::string(what) + ": component reliability outside [0, 1]");
    }
  }
}

}  // namespace

StructureFunction StructureFunction::from_path_sets(int n, std::vector<RotorSet> path_sets) {
  if (n < 1 || n > kMaxStructureRotors) {
    throw std::invalid_argument("StructureFunction: rotor count " + std::to_string(n) +
                                " outside [1, " + std::to_string(kMaxStructureRotors) + "]");
  }
  if (path_sets.empty()) {
    throw std::invalid_argument("StructureFunction: no path set (the system can never work)");
  }
  const RotorSet all = all_rotors(n);
  for (RotorSet p : path_sets) {
    if (p == 0) throw std::invalid_argument("StructureFunction: empty path set");
    if (!is_subset(p, all)) {
      throw std::invalid_argument("StructureFunction: path set " + to_string(p) +
                                  " holds a rotor outside 1.." + std::to_string(n));
    }
  }

  StructureFunction phi;
  phi.n_ = n;
  phi.paths_ = minimal_sets(std::move(path_sets));
  sort_lexicographic(phi.paths_);

  // Work over the relevant rotors only (those in some minimal path set): a
  // rotor outside every path never changes Phi, so no term and no minimal cut
  // set contains it. m <= n compact bits.
  RotorSet relevant = 0;
  for (RotorSet p : phi.paths_) relevant |= p;
  std::array<int, kMaxRotors + 1> map{};
  const int m = compact_map(relevant, map);
  const std::size_t N = std::size_t{1} << m;

  // Truth table of Phi over all 2^m up-sets: mark the paths, then close
  // upwards (superset zeta transform, O(m 2^m)).
  std::vector<std::int64_t> f(N, 0);
  for (RotorSet p : phi.paths_) f[to_compact(p, map, m)] = 1;
  for (int i = 0; i < m; ++i) {
    const std::size_t bit = std::size_t{1} << i;
    for (std::size_t S = 0; S < N; ++S) {
      if ((S & bit) != 0) f[S] |= f[S ^ bit];
    }
  }

  // Minimal cut sets: complements (inside the relevant rotors) of the maximal
  // failed up-sets S (Phi(S) = 0 and Phi(S + i) = 1 for every i outside S).
  // They are exactly the minimal transversals of the minimal path sets.
  for (std::size_t S = 0; S < N; ++S) {
    if (f[S] != 0) continue;
    bool maximal = true;
    for (int i = 0; i < m && maximal; ++i) {
      const std::size_t bit = std::size_t{1} << i;
      if ((S & bit) == 0 && f[S | bit] == 0) maximal = false;
    }
    if (maximal) phi.cuts_.push_back(from_compact(static_cast<RotorSet>((N - 1) & ~S), map));
  }
  sort_lexicographic(phi.cuts_);

  // Moebius inversion (O(m 2^m)): c_T = sum_{S subset T} (-1)^{|T|-|S|} Phi(S).
  for (int i = 0; i < m; ++i) {
    const std::size_t bit = std::size_t{1} << i;
    for (std::size_t S = 0; S < N; ++S) {
      if ((S & bit) != 0) f[S] -= f[S ^ bit];
    }
  }
  for (std::size_t T = 0; T < N; ++T) {
    if (f[T] != 0) phi.terms_.push_back({from_compact(static_cast<RotorSet>(T), map), f[T]});
  }
  std::sort(phi.terms_.begin(), phi.terms_.end(), [](const Term& a, const Term& b) {
    const int sa = set_size(a.rotors), sb = set_size(b.rotors);
    if (sa != sb) return sa < sb;
    // Same size: lexicographic on the ascending rotor lists. The first rotor
    // where they differ is the lowest bit of a ^ b; the set holding it comes first.
    const RotorSet d = a.rotors ^ b.rotors;
    return d != 0 && (a.rotors & (d & (~d + 1u))) != 0;
  });
  phi.coefficients_.reserve(phi.terms_.size());
  for (const Term& t : phi.terms_) phi.coefficients_.push_back(static_cast<double>(t.coefficient));
  return phi;
}

bool StructureFunction::operator()(RotorSet up) const {
  return std::any_of(paths_.begin(), paths_.end(), [up](RotorSet p) { return is_subset(p, up); });
}

double StructureFunction::reliability(std::span<const double> R) const {
  check_probabilities(R, n_, "StructureFunction::reliability");
  double sum = 0.0;
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    double prod = coefficients_[k];
    for (RotorSet s = terms_[k].rotors; s != 0; s &= s - 1u) {
      prod *= R[static_cast<std::size_t>(std::countr_zero(s))];
    }
    sum += prod;
  }
  return sum;
}

void StructureFunction::birnbaum(std::span<const double> R, std::span<double> I_B) const {
  check_probabilities(R, n_, "StructureFunction::birnbaum");
  if (I_B.size() != static_cast<std::size_t>(n_)) {
    throw std::invalid_argument("StructureFunction::birnbaum: I_B has size " +
                                std::to_string(I_B.size()) + ", expected " + std::to_string(n_));
  }
  std::fill(I_B.begin(), I_B.end(), 0.0);
  // Per term T: I_B,i += c_T prod_{j in T, j != i} R_j for every i in T, with
  // prefix and suffix products (no division, so R_j = 0 is fine): O(|T|).
  std::array<int, kMaxRotors + 1> idx{};
  std::array<double, kMaxRotors + 1> prefix{};
  for (std::size_t k = 0; k < terms_.size(); ++k) {
    int len = 0;
    double p = coefficients_[k];
    for (RotorSet s = terms_[k].rotors; s != 0; s &= s - 1u) {
      const int i = std::countr_zero(s);
      idx[static_cast<std::size_t>(len)] = i;
      prefix[static_cast<std::size_t>(len)] = p;  // c_T times the product of the rotors before i
      p *= R[static_cast<std::size_t>(i)];
      ++len;
    }
    double suffix = 1.0;
    for (int q = len - 1; q >= 0; --q) {
      const auto i = static_cast<std::size_t>(idx[static_cast<std::size_t>(q)]);
      I_B[i] += prefix[static_cast<std::size_t>(q)] * suffix;
      suffix *= R[i];
    }
  }
}

}  // namespace hamr::reliability
