#pragma once
/// @file ulog_writer.hpp
/// Writing a ULog file (ulog_format.hpp) that PX4's tools read: the header
/// (version 1), a flag bits message (no incompat bit; compat bit 0 when
/// default parameters were added), the formats, info, multi-info, initial and
/// default parameters, then the data section in the order of the calls:
/// subscriptions, data rows (without their trailing _padding, as PX4 writes
/// them), logged strings, parameter changes, dropouts and sync messages.
///
/// Use (a simulation logging a topic):
///   UlogWriter w(start_us);
///   w.add_info("sys_name", "hamr");
///   w.add_parameter("CA_ROTOR_COUNT", std::int32_t{8});
///   w.add_format(px4::actuator_motors());                 // or any Format
///   const std::uint16_t motors = w.subscribe("actuator_motors");
///   w.append(motors, t_us, values);   // every column but the timestamp, in row order
///   // or by name: Row r = w.row(motors); r.set("control[3]", 0.5); w.append(r);
///   w.log(LogLevel::Warning, t_us, "rotor 1 failed");
///   w.save("out/run.ulg");           // atomically (hamr::AtomicOutput)
///
/// The whole file is built in memory. Formats and definitions may be added at
/// any time before bytes(): they are written before the data section. A
/// nested format must be added before the formats that use it (so no cycle
/// can be built). Misuse (bad names or types, values out of their type's
/// range, a row of another topic, a message over 65535 bytes) throws
/// std::invalid_argument (FormatError for formats), an unknown field path
/// std::out_of_range (Layouts::field); nothing is written then.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hamr/flightlog/ulog_format.hpp"
#include "hamr/flightlog/ulog_layout.hpp"

namespace hamr {
class AtomicOutput;
}

namespace hamr::flightlog {

/// One data row of a subscription, zero-initialised; fields are set by path
/// (Layouts::field) or by a FieldRef looked up once.
class Row {
 public:
  std::uint16_t msg_id() const { return msg_id_; }
  FieldRef field(std::string_view path) const { return layouts_->field(format_, path); }
  /// Sets the value, converted to the field's type (encode_number's checks).
  Row& set(std::string_view path, double v) { return set(field(path), v); }
  Row& set(FieldRef f, double v);
  /// Sets an integer field exactly (a uint64_t timestamp beyond 2^53).
  Row& set_uint(FieldRef f, std::uint64_t v);
  std::span<const std::uint8_t> bytes() const { return bytes_; }

 private:
  friend class UlogWriter;
  Row(std::shared_ptr<const Layouts> layouts, int format, std::uint16_t msg_id, std::size_t size)
      : layouts_(std::move(layouts)), format_(format), msg_id_(msg_id), bytes_(size, 0) {}
  std::shared_ptr<const Layouts> layouts_;
  int format_;
  std::uint16_t msg_id_;
  std::vector<std::uint8_t> bytes_;
};

class UlogWriter {
 public:
  /// `start_time_us`: the header's timestamp (when logging started).
  explicit UlogWriter(std::uint64_t start_time_us = 0);
  ~UlogWriter();
  UlogWriter(UlogWriter&&) noexcept;
  UlogWriter& operator=(UlogWriter&&) noexcept;

  // ---- Definitions ----------------------------------------------------

  /// Adds a format (checked as ulog_layout.hpp says; its nested formats
  /// must exist). Throws FormatError.
  void add_format(const Format& format);
  /// An info message 'I' with a char[N] value, or any typed value.
  void add_info(std::string_view name, std::string_view text);
  void add_info(std::string_view name, const InfoValue& value);
  /// A multi-info message 'M'; `continued` appends to the previous entry of `name`.
  void add_multi_info(std::string_view name, const InfoValue& value, bool continued = false);
  /// An initial parameter 'P' (int32_t or float: pass std::int32_t{8} or 0.5f).
  void add_parameter(std::string_view name, ParamValue value);
  /// A default parameter 'Q'; `types`: bit 0 system default, bit 1 configuration.
  void add_default_parameter(std::string_view name, ParamValue value, std::uint8_t types = 1);

  // ---- Data section, in call order -------------------------------------

  /// Subscribes format `format` (it needs a "uint64_t timestamp" field) as
  /// the next msg_id (0, 1, ...), which it returns.
  std::uint16_t subscribe(std::string_view format, std::uint8_t multi_id = 0);
  /// A zero row of subscription `msg_id`, to be filled and appended.
  Row row(std::uint16_t msg_id) const;
  /// Appends a row (its timestamp field included).
  void append(const Row& row);
  /// Appends a row from its timestamp and `values`: one per column of the
  /// format (Layouts::columns) except the timestamp, in row order.
  void append(std::uint16_t msg_id, std::uint64_t timestamp_us, std::span<const double> values);
  void append(std::uint16_t msg_id, std::uint64_t timestamp_us, std::initializer_list<double> values) {
    append(msg_id, timestamp_us, std::span<const double>(values.begin(), values.size()));
  }
  /// A logged string 'L', or 'C' with a tag.
  void log(LogLevel level, std::uint64_t time_us, std::string_view text, std::optional<std::uint16_t> tag = {});
  /// A parameter change ('P' in the data section, so after a subscribe() or
  /// log(): before them a 'P' message is an initial value).
  void change_parameter(std::string_view name, ParamValue value);
  void dropout(std::uint16_t duration_ms);
  void sync();

  /// The columns of subscription `msg_id` that append() takes values for.
  std::vector<Column> value_columns(std::uint16_t msg_id) const;

  // ---- Output ------------------------------------------------------------

  /// The whole file.
  std::string bytes() const;
  /// Stages the file as `relative` in `out` (committed with the caller's outputs).
  void stage(AtomicOutput& out, const std::filesystem::path& relative) const;
  /// Writes the file atomically: it appears complete or not at all
  /// (AtomicOutput in its directory). Throws std::runtime_error on I/O errors.
  void save(const std::filesystem::path& file) const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace hamr::flightlog
