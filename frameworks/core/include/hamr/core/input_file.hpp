#pragma once
/// @file input_file.hpp
/// Reading one input file (a URDF airframe, a mission or campaign YAML file),
/// the one way every loader of hamr reads its files.
///
/// Only a regular file is read, and at most max_bytes of it:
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
  const char* kind;       ///< "a URDF airframe", ... (in the size message)
  std::size_t max_bytes;
};

/// The whole content of the regular file `path`, at most limit.max_bytes long.
std::string read_input_file(const std::string& path, const FileLimit& limit);

}  // namespace hamr
