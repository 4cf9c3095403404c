#pragma once
/// @file ulog_reader.hpp
/// Reading a PX4 ULog file (ulog_format.hpp) into a FlightLog: one pass over
/// the bytes, every message checked against the file's end before it is read,
/// every count bounded (hamr/core/input_limits.hpp, kUlogFile .. kMaxUlogEvents).
///
/// What is kept:
///  - the header (version, start time) and the flag bits;
///  - the formats, resolved (ulog_layout.hpp), and one Topic per subscription:
///    its rows as raw bytes of the logged size (a trailing _padding field
///    is dropped) and the value of its "timestamp" field per row;
///  - info ('I', last value of a key wins), multi-info ('M', a continued
///    entry appended to the previous list of its key), initial parameters
///    ('P' in the definitions), parameter changes ('P' in the data section,
///    timed by the latest data timestamp before them, as pyulog does),
///    default parameters ('Q'), logged strings ('L', 'C'), dropouts ('O',
///    timed like parameter changes), the count of sync messages ('S').
///  - appended data (incompat bit 0): the data section is read up to the
///    first appended offset (a message cut by it is discarded and counted),
///    then from each offset on, as if it were one data section.
///
/// What is refused, as hamr::InputError(file, element, problem) with the
/// element "header", "flag bits", "format 'NAME'[, field 'F']" or
/// "<kind> at byte N" ("data message at byte 1234"):
///  - a file shorter than the header, a wrong magic;
///  - unknown incompat flag bits; appended offsets that are not increasing,
///    point into the header or definitions, or lie past the end of the file;
///    a flag bits message that is not the first message or is too short;
///  - a message too short for its fixed fields, a key or value that does not
///    fit its message, a value whose size is not its type's, a parameter that
///    is not int32_t or float, a default parameter without a default type;
///  - formats that fail resolution (unknown types, cycles, nesting, sizes,
///    names, limits: ulog_layout.hpp), checked at the end of the definitions;
///  - a subscription of an unknown format, or of a format without a
///    "uint64_t timestamp" field, a msg_id subscribed twice, the same
///    format and multi_id subscribed twice;
///  - a data message whose size is not between its format's logged size and
///    its size;
///  - more formats, subscriptions, info entries, parameters or events than
///    the limits; a file larger than kUlogFile (read_ulog_file).
/// A corrupt message is refused, not skipped: unlike pyulog, the reader does
/// not search for the next sync message ('S' is counted, not used).
/// What is skipped and counted (FlightLog::skipped): messages of unknown
/// types (the specification requires it), formats in the data section,
/// unsubscriptions, and data for a msg_id without a subscription (pyulog
/// skips it too, with a warning; a log cut and appended can carry it).
///
/// A cut log: a message of the data section cut by the end of the file is
/// discarded (the specification requires reading logs that end abruptly, as
/// a power loss leaves them) and reported in FlightLog::cut_end, unless
/// ReadOptions::allow_cut_end is false, which makes it an InputError. A file
/// cut in its header or definitions section has no data to read: always an
/// InputError ("the log is cut in its definitions section").

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hamr/flightlog/ulog_format.hpp"
#include "hamr/flightlog/ulog_layout.hpp"

namespace hamr::flightlog {

struct ReadOptions {
  /// Discard a last message of the data section cut by the end of the file
  /// (true) or refuse the file (false).
  bool allow_cut_end = true;
};

/// The data of one subscription ('A'): its rows and their timestamps.
class Topic {
 public:
  Topic(std::shared_ptr<const Layouts> layouts, int format, std::uint16_t msg_id, std::uint8_t multi_id);

  const std::string& name() const { return (*layouts_)[format_].name; }
  std::uint8_t multi_id() const { return multi_id_; }
  std::uint16_t msg_id() const { return msg_id_; }
  const Format& format() const { return layouts_->formats()[format_]; }

  /// Rows (data messages) read.
  std::size_t size() const { return timestamps_.size(); }
  bool empty() const { return timestamps_.empty(); }
  /// Bytes per row: the format's logged size.
  std::size_t row_size() const { return row_size_; }
  /// Row i (its raw bytes, row_size() of them), all rows back to back.
  std::span<const std::uint8_t> row(std::size_t i) const { return {rows_.data() + i * row_size_, row_size_}; }
  std::span<const std::uint8_t> data() const { return rows_; }
  /// The "timestamp" field of each row [us].
  const std::vector<std::uint64_t>& timestamps() const { return timestamps_; }

  /// Where the basic value `path` lies in a row ("control[3]",
  /// "esc[0].esc_rpm"); throws std::out_of_range (Layouts::field).
  FieldRef field(std::string_view path) const { return layouts_->field(format_, path); }
  /// The value `path` of every row as a double (integers beyond 2^53 rounded).
  std::vector<double> column(std::string_view path) const { return column(field(path)); }
  std::vector<double> column(FieldRef f) const;
  /// Every basic value of a row, padding left out, in row order.
  std::vector<Column> columns() const { return layouts_->columns(format_); }

  /// Appends one row (the reader's hot path): `row` holds at least
  /// row_size() bytes, of which row_size() are kept.
  void append(const std::uint8_t* row, std::uint64_t timestamp) {
    rows_.insert(rows_.end(), row, row + row_size_);
    timestamps_.push_back(timestamp);
  }

 private:
  std::shared_ptr<const Layouts> layouts_;
  int format_;
  std::uint16_t msg_id_;
  std::uint8_t multi_id_;
  std::size_t row_size_;
  std::vector<std::uint8_t> rows_;
  std::vector<std::uint64_t> timestamps_;
};

struct ParameterChange {
  std::uint64_t time_us = 0;  ///< the latest data timestamp before the change
  std::string name;
  ParamValue value;
  bool operator==(const ParameterChange&) const = default;
};

/// Defaults ('Q') by default type: bit 0 the system default, bit 1 the
/// default of the current configuration (airframe). Other bits are ignored.
struct DefaultParameters {
  std::map<std::string, ParamValue, std::less<>> system;
  std::map<std::string, ParamValue, std::less<>> configuration;
};

struct LoggedMessage {
  std::uint8_t level = 0;            ///< ASCII '0'..'7' (log_level_name)
  std::optional<std::uint16_t> tag;  ///< tagged strings ('C') only
  std::uint64_t time_us = 0;
  std::string text;  ///< raw bytes: escape before printing (hamr::printable)
  bool operator==(const LoggedMessage&) const = default;
};

struct Dropout {
  std::uint64_t time_us = 0;  ///< the latest data timestamp before it
  std::uint16_t duration_ms = 0;
  bool operator==(const Dropout&) const = default;
};

/// What the reader skipped (see the file comment).
struct Skipped {
  std::size_t unknown_type = 0;    ///< messages of an unknown msg_type
  std::size_t unknown_msg_id = 0;  ///< data messages without a subscription
  std::size_t ignored = 0;         ///< formats in the data section, unsubscriptions
  std::size_t cut_at_append = 0;   ///< messages cut by an appended offset
};

/// A message cut by the end of the file: where it starts and how many bytes
/// are missing.
struct CutEnd {
  std::size_t offset = 0;
  std::size_t missing = 0;
};

struct TopicSummary {
  std::string name;
  std::uint8_t multi_id = 0;
  std::uint16_t msg_id = 0;
  std::size_t rows = 0;
};

/// A whole log.
struct FlightLog {
  std::string file;  ///< the path read, or the name given to read_ulog
  std::uint8_t version = 0;
  std::uint64_t start_time_us = 0;  ///< the header's timestamp
  /// The latest data timestamp, at least start_time_us (pyulog's last_timestamp).
  std::uint64_t last_time_us = 0;
  std::optional<FlagBits> flag_bits;  ///< absent in version-1 logs without 'B'

  std::shared_ptr<const Layouts> layouts;  ///< the formats, resolved
  std::vector<Topic> subscriptions;        ///< in the order of their 'A' messages

  std::map<std::string, InfoValue, std::less<>> info;
  std::map<std::string, std::vector<std::vector<InfoValue>>, std::less<>> multi_info;
  std::map<std::string, ParamValue, std::less<>> parameters;  ///< initial values
  std::vector<ParameterChange> parameter_changes;
  DefaultParameters default_parameters;
  std::vector<LoggedMessage> messages;  ///< 'L' and 'C' in file order
  std::vector<Dropout> dropouts;
  std::size_t sync_messages = 0;
  Skipped skipped;
  std::optional<CutEnd> cut_end;

  const std::vector<Format>& formats() const;
  /// The subscription of format `name` with `multi_id`; throws std::out_of_range.
  const Topic& topic(std::string_view name, std::uint8_t multi_id = 0) const;
  /// The same, or nullptr.
  const Topic* find_topic(std::string_view name, std::uint8_t multi_id = 0) const;
  /// Every subscription: name, multi_id, msg_id and rows.
  std::vector<TopicSummary> topics() const;
  /// The text of a char[N] info entry, or nullopt (absent or not text).
  std::optional<std::string> info_text(std::string_view key) const;
};

/// Reads the regular file `path` (hamr::read_input_file, limits::kUlogFile).
FlightLog read_ulog_file(const std::string& path, const ReadOptions& options = {});

/// Reads a log held in memory; `name` stands for the file in errors.
FlightLog read_ulog(std::string_view bytes, const std::string& name = "<memory>", const ReadOptions& options = {});

}  // namespace hamr::flightlog
