#pragma once
// Shared plumbing of the libFuzzer targets: the expected-outcome contract
// (success or hamr::InputError; anything else is a bug) and a per-process
// temporary file for loaders that take a path.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "hamr/core/error.hpp"

namespace hamr::fuzz {

/// Runs f(); returns normally on success or hamr::InputError, aborts (a
/// libFuzzer crash, input kept as an artifact) on any other exception.
template <class F>
void expect_success_or_input_error(const char* target, F&& f) {
  try {
    f();
  } catch (const hamr::InputError&) {
    // the documented outcome for malformed input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: unexpected exception (not hamr::InputError): %s\n", target, e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "%s: unexpected non-std exception\n", target);
    std::abort();
  }
}

/// A file under the temp directory named after the target and the pid (one
/// per fuzzing process, so parallel -jobs/-workers do not collide),
/// overwritten with each input and removed at exit.
class TempInputFile {
 public:
  TempInputFile(const std::string& target, const std::string& extension)
      : path_(
            (std::filesystem::temp_directory_path() / ("hamr_" + target + "_" + std::to_string(::getpid()) + extension))
                .string()) {}
  ~TempInputFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TempInputFile(const TempInputFile&) = delete;
  TempInputFile& operator=(const TempInputFile&) = delete;

  /// Writes the input bytes and returns the path.
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
      std::fprintf(stderr, "cannot write %s\n", path_.c_str());
      std::abort();
    }
    return path_;
  }

 private:
  std::string path_;
};

}  // namespace hamr::fuzz
