// libFuzzer target: hamr::load_airframe_from_string on arbitrary bytes.
// Expected outcome: an Airframe or hamr::InputError. Any other exception, a
// crash or a sanitizer report is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "hamr/airframe/urdf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  hamr::fuzz::expect_success_or_input_error("fuzz_airframe",
                                            [&] { (void)hamr::load_airframe_from_string(xml, "fuzz_input.urdf"); });
  return 0;
}
