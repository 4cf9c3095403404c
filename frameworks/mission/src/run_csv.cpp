#include "hamr/mission/run_csv.hpp"

#include <cstdio>
#include <sstream>

namespace hamr::mission {

std::string run_csv(const RunResult& r) {
  std::ostringstream o;
  const int n = r.samples.empty() ? 0 : static_cast<int>(r.samples.front().u.size());
  o << "t";
  for (const char* name : kStateColumns) o << "," << name;
  o << ",x_ref,y_ref,z_ref,psi_ref";
  for (int i = 1; i <= n; ++i) o << ",u" << i;
  for (int i = 1; i <= n; ++i) o << ",R" << i;
  o << ",R_S,position_error,unallocated\n";
  char buf[64];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.9g", v);
    o << buf;
  };
  for (const Sample& s : r.samples) {
    std::snprintf(buf, sizeof buf, "%.4f", s.t);
    o << buf;
    for (int k = 0; k < 12; ++k) put(s.x(k));
    for (int k = 0; k < 3; ++k) put(s.position_ref(k));
    put(s.yaw_ref);
    for (int i = 0; i < n; ++i) put(s.u(i));
    for (int i = 0; i < n; ++i) put(s.R(i));
    put(s.R_S);
    put(s.position_error);
    put(s.unallocated);
    o << "\n";
  }
  return o.str();
}

}  // namespace hamr::mission
