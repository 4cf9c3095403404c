#pragma once
/// @file ulog_format.hpp
/// PX4's ULog file format: the constants, types and encodings the reader
/// (ulog_reader.hpp) and the writer (ulog_writer.hpp) share. No Debian
/// package reads ULog, so hamr has its own implementation of the published
/// specification ("ULog File Format", PX4 user guide, dev_log/ulog_file_format);
/// this comment is its summary in hamr's words.
///
/// A file is a 16-byte header followed by messages, all little endian:
///   header   = magic "ULog" 01 12 35 (7 bytes), version (1 byte, 1 today),
///              start time (uint64, microseconds)
///   message  = msg_size (uint16: bytes after this 3-byte header), msg_type
///              (one ASCII letter), then msg_size bytes of body.
/// So a message body holds at most 65535 bytes, and a data row at most 65533.
///
/// The definitions section comes first and ends at the first subscription
/// ('A') or logged string ('L', 'C'):
///   'B' flag bits (the first message, when present): compat_flags[8],
///       incompat_flags[8], appended_offsets uint64[3]; longer bodies are
///       allowed (extra bytes ignored). Compat bit 0: the log has default
///       parameters. Incompat bit 0: data was appended at the non-zero
///       offsets (a crash dump after a log cut mid-message); a reader must
///       refuse any other incompat bit.
///   'F' format: "name:type field;type[N] field;..." where type is a basic
///       type or another format's name (nesting, no cycles). Field names are
///       [a-zA-Z0-9_], message names [a-zA-Z0-9_-/]. Fields whose name starts
///       with "_padding" are alignment bytes: never shown; a trailing one may
///       be left out of data messages. A subscribed format has a
///       "uint64_t timestamp" field (microseconds).
///   'I' info: key_len (uint8), key "type name", value (the rest). 'M'
///       multi-info: is_continued (uint8) first; a continued entry belongs
///       to the previous one with its key. 'P' parameter (int32_t or float),
///       'Q' default parameter: default_types (uint8: bit 0 system default,
///       bit 1 default of this configuration) first.
/// The data section:
///   'A' subscription: multi_id (uint8), msg_id (uint16), format name.
///   'D' data: msg_id (uint16), then one row of the format.
///   'L' logged string: level (uint8, ASCII '0' emergency .. '7' debug),
///       timestamp (uint64), text. 'C' the same with a uint16 tag after the level.
///   'O' dropout: duration (uint16, milliseconds). 'S' sync: 8 magic bytes.
///   'R' unsubscription (unused by PX4). 'I', 'M', 'P' (a parameter change)
///       and 'Q' may appear here too.
/// Unknown message types are skipped; a log that ends inside a message is a
/// cut log whose last message is discarded. Strings carry no NUL terminator.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hamr::flightlog {

static_assert(std::endian::native == std::endian::little,
              "the ULog encoding is little endian; hamr reads and writes it with memcpy on a little-endian host");

// ---- Framing ---------------------------------------------------------------

inline constexpr std::array<std::uint8_t, 7> kMagic{0x55, 0x4c, 0x6f, 0x67, 0x01, 0x12, 0x35};
inline constexpr std::uint8_t kFileVersion = 1;       ///< the version hamr writes
inline constexpr std::size_t kHeaderSize = 16;        ///< magic, version, start time
inline constexpr std::size_t kMessageHeaderSize = 3;  ///< msg_size (uint16), msg_type
inline constexpr std::size_t kMaxMessageBody = 65535;
inline constexpr std::array<std::uint8_t, 8> kSyncMagic{0x2F, 0x73, 0x13, 0x20, 0x25, 0x0C, 0xBB, 0x12};

/// The message types (msg_type) of the specification.
enum class MessageType : std::uint8_t {
  FlagBits = 'B',
  Format = 'F',
  Info = 'I',
  MultiInfo = 'M',
  Parameter = 'P',
  DefaultParameter = 'Q',
  Subscription = 'A',
  Unsubscription = 'R',
  Data = 'D',
  Logging = 'L',
  TaggedLogging = 'C',
  Sync = 'S',
  Dropout = 'O',
};

/// "format message", "data message", ... ("message of type 0x07" for others).
std::string message_kind(std::uint8_t msg_type);

// ---- Flag bits ('B') -------------------------------------------------------

inline constexpr std::size_t kFlagBitsSize = 40;                ///< the body PX4 writes (8 + 8 + 3 x 8)
inline constexpr std::uint8_t kCompatDefaultParameters = 0x01;  ///< compat_flags[0] bit 0
inline constexpr std::uint8_t kIncompatDataAppended = 0x01;     ///< incompat_flags[0] bit 0

struct FlagBits {
  std::array<std::uint8_t, 8> compat{};
  std::array<std::uint8_t, 8> incompat{};
  std::array<std::uint64_t, 3> appended_offsets{};
  bool operator==(const FlagBits&) const = default;
};

// ---- Field types -----------------------------------------------------------

enum class BasicType : std::uint8_t {
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float,
  Double,
  Bool,
  Char
};

/// Bytes of one value: 1, 2, 4 or 8.
std::size_t type_size(BasicType t);
/// The specification's name: "int8_t", ..., "float", "double", "bool", "char".
std::string_view type_name(BasicType t);
/// The basic type called `name`, or nullopt (a nested format's name).
std::optional<BasicType> basic_type(std::string_view name);

/// One field of a format as the log writes it.
struct Field {
  std::string type;              ///< a basic type name ("float") or a format name ("esc_report")
  std::string name;              ///< [a-zA-Z0-9_]; "_padding..." for alignment bytes
  std::uint32_t array_size = 0;  ///< 0: a scalar; N >= 1: type[N]
  bool is_padding() const { return name.starts_with("_padding"); }
  bool operator==(const Field&) const = default;
};

/// A format ('F' message): a message name and its fields, in order.
struct Format {
  std::string name;
  std::vector<Field> fields;
  bool operator==(const Format&) const = default;
};

/// A bad format: `element` names it ("format 'a'", "format 'a', field 'x'"),
/// `problem` says what is wrong. what() is "ELEMENT: PROBLEM".
class FormatError : public std::invalid_argument {
 public:
  FormatError(std::string element, std::string problem)
      : std::invalid_argument(element + ": " + problem), element_(std::move(element)), problem_(std::move(problem)) {}
  const std::string& element() const { return element_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string element_, problem_;
};

/// "type" or "type[N]" split: the type name and the array size (nullopt
/// without brackets). nullopt when the brackets or N (1 to 5 digits, at most
/// 65535) are malformed.
struct TypeText {
  std::string_view type;
  std::optional<std::uint32_t> array_size;
};
std::optional<TypeText> parse_type_text(std::string_view text);

/// The body of a format message, "name:type field;type[N] field;...", split
/// into its fields (empty pieces between ';' are skipped; N must be 1 to
/// 65535). Only the syntax is checked here, names and types by Layouts.
/// Throws FormatError("format 'NAME'", problem); stops at more than
/// limits::kMaxUlogFields fields.
Format parse_format(std::string_view text);

/// "float[12]" or "uint64_t".
std::string field_type_text(const Field& f);
/// The body of the format message: "name:type field;type[N] field;".
std::string format_text(const Format& f);

/// [a-zA-Z0-9_-/]+ (message, info and parameter names).
bool is_message_name(std::string_view s);
/// [a-zA-Z0-9_]+ (field names).
bool is_field_name(std::string_view s);

// ---- Values ----------------------------------------------------------------

/// A little-endian value of type T at p (any alignment).
template <class T>
T load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/// The value of type t at p as a double (integers above 2^53 are rounded).
double decode_number(BasicType t, const std::uint8_t* p);

/// Writes v as type t at p. Integer and bool types need a whole number within
/// their range, float a value within its range (NaN and infinities pass);
/// throws std::invalid_argument otherwise.
void encode_number(BasicType t, double v, std::uint8_t* p);

/// A typed value of an info, multi-info or parameter message ("type name"
/// key): the type, the array size (0 for a scalar) and the raw bytes.
struct InfoValue {
  BasicType type = BasicType::Char;
  std::optional<std::uint32_t> array_size;  ///< nullopt: a scalar; N: type[N] (PX4 writes char[0] too)
  std::string bytes;                        ///< count() * type_size(type) bytes, little endian

  /// char[N] text, or a scalar or array of another type.
  static InfoValue text(std::string_view s);
  static InfoValue of(std::int32_t v);
  static InfoValue of(std::uint32_t v);
  static InfoValue of(std::int64_t v);
  static InfoValue of(std::uint64_t v);
  static InfoValue of(float v);
  static InfoValue of(double v);

  std::size_t count() const { return array_size.value_or(1); }
  bool is_text() const { return type == BasicType::Char; }
  /// "char[40]", "uint32_t".
  std::string type_text() const;
  /// Element i as a double (see decode_number); i < count().
  double number(std::size_t i = 0) const;
  /// Element i as a whole number: exact for integer types (a uint64_t above
  /// 2^63 wraps) and bool; a float or double is truncated (0 if NaN or
  /// beyond +-9.2e18).
  std::int64_t integer(std::size_t i = 0) const;
  bool operator==(const InfoValue&) const = default;
};

/// A parameter value: PX4 parameters are int32_t or float.
using ParamValue = std::variant<std::int32_t, float>;
inline double param_number(const ParamValue& v) {
  return std::holds_alternative<std::int32_t>(v) ? std::get<std::int32_t>(v) : std::get<float>(v);
}

// ---- Logged strings --------------------------------------------------------

/// The level byte of 'L' and 'C' messages (the Linux kernel's, as ASCII digits).
enum class LogLevel : std::uint8_t {
  Emergency = '0',
  Alert = '1',
  Critical = '2',
  Error = '3',
  Warning = '4',
  Notice = '5',
  Info = '6',
  Debug = '7',
};
/// "EMERGENCY" .. "DEBUG", "UNKNOWN" for any other byte.
std::string_view log_level_name(std::uint8_t level);

}  // namespace hamr::flightlog
