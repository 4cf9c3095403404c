// The only translation unit of hamr that includes CGAL.
#include "hamr/exact/exact_predicates.hpp"

#include <CGAL/Exact_rational.h>

namespace hamr::exact {

using Q = CGAL::Exact_rational;

double exact_sum(std::span<const double> values) {
  Q sum(0);
  for (double v : values) sum += Q(v);
  return CGAL::to_double(sum);
}

}  // namespace hamr::exact
