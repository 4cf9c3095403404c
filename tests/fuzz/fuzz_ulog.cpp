// libFuzzer target: hamr::flightlog::read_ulog on arbitrary bytes.
// Expected outcome: a FlightLog or hamr::InputError, with the default options
// and with ReadOptions::allow_cut_end = false. For a log that reads, every
// value of every topic is read back through its column name (the path
// parser and the layouts on the fuzzed formats), and the model is checked:
// rows hold row_size() bytes each, every column lies inside the row, the last
// timestamp is at least the start time, the strict read refuses only a cut
// end. Any other exception, a failed check, a crash or a sanitizer report is
// a bug.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "fuzz_support.hpp"
#include "hamr/flightlog/ulog_reader.hpp"

namespace {

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz_ulog: check failed: %s\n", what);
    std::abort();
  }
}

void exercise(const hamr::flightlog::FlightLog& log) {
  using namespace hamr::flightlog;
  check(log.last_time_us >= log.start_time_us, "last_time_us >= start_time_us");
  for (std::size_t k = 0; k < log.subscriptions.size(); ++k) {
    const Topic& t = log.subscriptions[k];
    check(t.data().size() == t.size() * t.row_size(), "rows hold row_size() bytes each");
    if (k < 100) check(log.find_topic(t.name(), t.multi_id()) == &t, "find_topic() finds the subscription");
    for (const Column& c : t.columns()) {
      check(c.field.offset + type_size(c.field.type) <= t.row_size(), "columns lie inside the row");
      check(t.field(c.name) == c.field, "a column's name reads back as its field");
      check(t.column(c.field).size() == t.size(), "one value per row");
    }
  }
  for (const auto& [key, value] : log.info) {
    check(value.bytes.size() == value.count() * type_size(value.type), "info values have their type's size");
    for (std::size_t i = 0; i < value.count(); ++i) (void)value.number(i), (void)value.integer(i);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  bool read = false, cut = false;
  hamr::fuzz::expect_success_or_input_error("fuzz_ulog", [&] {
    const hamr::flightlog::FlightLog log = hamr::flightlog::read_ulog(bytes, "fuzz_input.ulg");
    read = true;
    cut = log.cut_end.has_value();
    exercise(log);
  });
  bool strict_read = false;
  hamr::fuzz::expect_success_or_input_error("fuzz_ulog", [&] {
    (void)hamr::flightlog::read_ulog(bytes, "fuzz_input.ulg", {.allow_cut_end = false});
    strict_read = true;
  });
  check(strict_read == (read && !cut), "the strict read refuses exactly the cut logs");
  return 0;
}
