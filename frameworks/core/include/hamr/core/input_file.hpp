#pragma once
/// @file input_file.hpp
/// Reading one input file (a URDF airframe, a mission, campaign or
/// observation file, a parameter file, a ULog log, a campaign's partial
/// results and summary, an earlier report), the one way hamr reads a file
/// that a user or another program may have put there.
///
/// A path that is empty or holds a NUL byte (possible from Python or a
/// std::string) is refused before anything is opened: open(2) would read it
/// only up to the NUL and open another file. Only a regular file is read,
/// and at most max_bytes of it:
///  - the file is opened with O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC,
///    so that opening a FIFO (no writer) or a terminal never blocks;
///  - fstat() on the open descriptor decides: anything but a regular file
///    (a directory, a character or block device such as /dev/zero or
///    /dev/urandom, a FIFO, a socket) is refused by its kind, before any read;
///  - a file whose size exceeds max_bytes is refused; the read itself stops
///    after max_bytes + 1 bytes (files whose size fstat() does not know, or
///    that grow while read, are refused too), so memory stays bounded.
/// Symbolic links are followed (a link to a regular file is a normal input;
/// its target is what fstat() checks). Every failure is a hamr::InputError
/// (path, "file", problem) with the OS reason where there is one.

#include <cstddef>
#include <string>

namespace hamr {

/// A kind of input file and its largest size (hamr/core/input_limits.hpp).
struct FileLimit {
  const char* kind;  ///< "a URDF airframe", ... (in the size message)
  std::size_t max_bytes;
};

/// The whole content of the regular file `path`, at most limit.max_bytes long.
std::string read_input_file(const std::string& path, const FileLimit& limit);

/// The first `bytes` bytes of the regular file `path` (fewer when it is
/// shorter), with the same checks: for a file whose first lines tell what it
/// is (a campaign's partial results) before the whole is read.
std::string read_input_head(const std::string& path, const FileLimit& limit, std::size_t bytes);

}  // namespace hamr
