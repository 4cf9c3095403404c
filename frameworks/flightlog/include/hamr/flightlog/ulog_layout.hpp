#pragma once
/// @file ulog_layout.hpp
/// The formats of one log resolved into byte layouts: every field's offset
/// and size, nested formats included, the size of a row with and without its
/// trailing padding, the offset of the timestamp, and access to a field by
/// its path ("control[3]", "esc[0].esc_rpm"). The reader and the writer
/// resolve their formats through this one class.
///
/// Resolution checks every format (limits from hamr/core/input_limits.hpp):
///  - names: a message name [a-zA-Z0-9_-/] that is not a basic type, field
///    names [a-zA-Z0-9_], each at most kMaxUlogName bytes; no two formats and
///    no two fields of one format with the same name;
///  - 1 to kMaxUlogFields fields, array sizes 1 to 65535;
///  - every field type a basic type or a format of the log; no format may
///    include itself, directly or through others (A -> B -> A), and nesting
///    is at most kMaxUlogNesting levels deep;
///  - a format (nested ones expanded) holds at most 65535 bytes, the largest
///    message body, so every offset fits 16 bits and no size overflows.
/// The first violation is thrown as FormatError naming the format and field.
///
/// Rows: the bytes of a format in field order, without alignment gaps (ULog
/// fields are packed; PX4 inserts explicit _padding fields). logged_size is
/// the size without the trailing _padding fields, which PX4 leaves out of
/// its data messages; a data message holds logged_size to size bytes.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "hamr/flightlog/ulog_format.hpp"

namespace hamr::flightlog {

/// Where one basic value lies in a row.
struct FieldRef {
  BasicType type = BasicType::UInt8;
  std::uint32_t offset = 0;
  bool operator==(const FieldRef&) const = default;
};

/// One basic value of a row with its flattened name ("control[3]",
/// "esc[0].esc_rpm").
struct Column {
  std::string name;
  FieldRef field;
};

/// One field of a resolved format.
struct FieldLayout {
  std::string name;
  std::uint32_t count = 0;            ///< array size, 0 for a scalar
  std::uint32_t offset = 0;           ///< bytes from the start of the row
  std::uint32_t element_size = 0;     ///< bytes of one element
  BasicType type = BasicType::UInt8;  ///< when nested < 0
  int nested = -1;                    ///< index of the nested format, or -1
  bool padding = false;
};

struct FormatLayout {
  std::string name;
  std::vector<FieldLayout> fields;
  std::uint32_t size = 0;         ///< all fields
  std::uint32_t logged_size = 0;  ///< without the trailing _padding fields
  /// Offset of a top-level "uint64_t timestamp" field, when there is one.
  std::optional<std::uint32_t> timestamp;
  /// True when a field is called "timestamp" but is not a uint64_t scalar.
  bool bad_timestamp = false;
};

class Layouts {
 public:
  /// Resolves `formats` (see the file comment); throws FormatError.
  explicit Layouts(std::vector<Format> formats);

  const std::vector<Format>& formats() const { return formats_; }
  std::size_t size() const { return layouts_.size(); }
  const FormatLayout& operator[](std::size_t i) const { return layouts_[i]; }
  /// Index of the format called `name`, or -1.
  int find(std::string_view name) const;

  /// The basic value at `path` in a row of format `format`: field names
  /// joined by '.', each array element by its index ("esc[0].esc_rpm").
  /// Throws std::out_of_range naming what is missing (no such field, an
  /// index out of range or missing, a nested format or padding named).
  FieldRef field(int format, std::string_view path) const;

  /// Every basic value of a row of `format` within its logged size, padding
  /// left out, in row order: at most logged_size columns.
  std::vector<Column> columns(int format) const;

 private:
  void append_columns(int format, const std::string& prefix, std::uint32_t base, std::uint32_t end,
                      std::vector<Column>& out) const;
  std::vector<Format> formats_;
  std::vector<FormatLayout> layouts_;
  std::unordered_map<std::string, int> index_;
};

}  // namespace hamr::flightlog
