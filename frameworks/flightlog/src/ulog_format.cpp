#include "hamr/flightlog/ulog_format.hpp"

#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "hamr/core/input_limits.hpp"
#include "hamr/core/number.hpp"
#include "ulog_text.hpp"

namespace hamr::flightlog {
namespace {

struct TypeInfo {
  BasicType type;
  std::string_view name;
  std::size_t size;
};

constexpr std::array<TypeInfo, 12> kTypes{{
    {BasicType::Int8, "int8_t", 1},
    {BasicType::UInt8, "uint8_t", 1},
    {BasicType::Int16, "int16_t", 2},
    {BasicType::UInt16, "uint16_t", 2},
    {BasicType::Int32, "int32_t", 4},
    {BasicType::UInt32, "uint32_t", 4},
    {BasicType::Int64, "int64_t", 8},
    {BasicType::UInt64, "uint64_t", 8},
    {BasicType::Float, "float", 4},
    {BasicType::Double, "double", 8},
    {BasicType::Bool, "bool", 1},
    {BasicType::Char, "char", 1},
}};

const TypeInfo& info_of(BasicType t) { return kTypes[static_cast<std::size_t>(t)]; }

bool name_chars(std::string_view s, bool message) {
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    (message && (c == '-' || c == '/'));
    if (!ok) return false;
  }
  return true;
}

/// v as an integer type with limits [lo, hi] (hi + 1 a power of two, exact as a double).
template <class T>
void encode_whole(double v, std::uint8_t* p, BasicType t) {
  constexpr double lo = static_cast<double>(std::numeric_limits<T>::min());
  constexpr double past_hi = 2.0 * static_cast<double>(std::numeric_limits<T>::max() / 2 + 1);
  if (!(v >= lo && v < past_hi) || v != std::trunc(v)) {
    throw std::invalid_argument(number_text(v) + " is not a whole number within the range of " +
                                std::string(type_name(t)));
  }
  const T x = static_cast<T>(v);
  std::memcpy(p, &x, sizeof x);
}

template <class T>
InfoValue scalar(BasicType t, T v) {
  InfoValue out{t, std::nullopt, std::string(sizeof v, '\0')};
  std::memcpy(out.bytes.data(), &v, sizeof v);
  return out;
}

}  // namespace

std::string message_kind(std::uint8_t msg_type) {
  switch (static_cast<MessageType>(msg_type)) {
    case MessageType::FlagBits: return "flag bits message";
    case MessageType::Format: return "format message";
    case MessageType::Info: return "info message";
    case MessageType::MultiInfo: return "multi-info message";
    case MessageType::Parameter: return "parameter message";
    case MessageType::DefaultParameter: return "default parameter message";
    case MessageType::Subscription: return "subscription message";
    case MessageType::Unsubscription: return "unsubscription message";
    case MessageType::Data: return "data message";
    case MessageType::Logging: return "logged string message";
    case MessageType::TaggedLogging: return "tagged logged string message";
    case MessageType::Sync: return "sync message";
    case MessageType::Dropout: return "dropout message";
  }
  char text[32];
  std::snprintf(text, sizeof text, "message of type 0x%02x", msg_type);
  return text;
}

std::size_t type_size(BasicType t) { return info_of(t).size; }

std::string_view type_name(BasicType t) { return info_of(t).name; }

std::optional<BasicType> basic_type(std::string_view name) {
  for (const TypeInfo& i : kTypes) {
    if (i.name == name) return i.type;
  }
  return std::nullopt;
}

std::optional<TypeText> parse_type_text(std::string_view text) {
  const std::size_t open = text.find('[');
  if (open == std::string_view::npos) return TypeText{text, std::nullopt};
  const std::string_view digits = text.substr(open + 1, text.size() - open - (text.ends_with(']') ? 2 : 1));
  std::uint32_t n = 0;
  const char* last = digits.data() + digits.size();
  if (!text.ends_with(']') || digits.empty() || digits.size() > 5 ||
      std::from_chars(digits.data(), last, n).ptr != last || n > kMaxMessageBody) {
    return std::nullopt;
  }
  return TypeText{text.substr(0, open), n};
}

Format parse_format(std::string_view text) {
  const std::size_t colon = text.find(':');
  Format f;
  f.name = std::string(text.substr(0, colon));
  const std::string element = "format " + detail::shown(f.name);
  if (colon == std::string_view::npos) throw FormatError(element, "has no ':' after its name");
  std::string_view rest = text.substr(colon + 1);
  while (!rest.empty()) {
    const std::size_t semi = rest.find(';');
    const std::string_view piece = rest.substr(0, semi);
    rest = semi == std::string_view::npos ? std::string_view{} : rest.substr(semi + 1);
    if (piece.empty()) continue;
    if (f.fields.size() == limits::kMaxUlogFields) {
      throw FormatError(element, "has more than the limit of " + std::to_string(limits::kMaxUlogFields) + " fields");
    }
    const std::size_t space = piece.find(' ');
    const auto type = parse_type_text(piece.substr(0, space));
    if (space == std::string_view::npos || !type || type->array_size == 0u) {
      throw FormatError(element, "the field " + detail::shown(piece) +
                                     " is not 'type name' or 'type[N] name' with N from 1 to 65535");
    }
    f.fields.push_back(
        Field{std::string(type->type), std::string(piece.substr(space + 1)), type->array_size.value_or(0)});
  }
  return f;
}

std::string field_type_text(const Field& f) {
  return f.array_size == 0 ? f.type : f.type + "[" + std::to_string(f.array_size) + "]";
}

std::string format_text(const Format& f) {
  std::string out = f.name + ":";
  for (const Field& field : f.fields) out += field_type_text(field) + " " + field.name + ";";
  return out;
}

bool is_message_name(std::string_view s) { return name_chars(s, true); }

bool is_field_name(std::string_view s) { return name_chars(s, false); }

double decode_number(BasicType t, const std::uint8_t* p) {
  switch (t) {
    case BasicType::Int8: return load<std::int8_t>(p);
    case BasicType::UInt8: return load<std::uint8_t>(p);
    case BasicType::Int16: return load<std::int16_t>(p);
    case BasicType::UInt16: return load<std::uint16_t>(p);
    case BasicType::Int32: return load<std::int32_t>(p);
    case BasicType::UInt32: return load<std::uint32_t>(p);
    case BasicType::Int64: return static_cast<double>(load<std::int64_t>(p));
    case BasicType::UInt64: return static_cast<double>(load<std::uint64_t>(p));
    case BasicType::Float: return load<float>(p);
    case BasicType::Double: return load<double>(p);
    case BasicType::Bool: return p[0] != 0 ? 1.0 : 0.0;
    case BasicType::Char: return p[0];
  }
  return 0.0;
}

void encode_number(BasicType t, double v, std::uint8_t* p) {
  switch (t) {
    case BasicType::Int8: return encode_whole<std::int8_t>(v, p, t);
    case BasicType::UInt8: return encode_whole<std::uint8_t>(v, p, t);
    case BasicType::Int16: return encode_whole<std::int16_t>(v, p, t);
    case BasicType::UInt16: return encode_whole<std::uint16_t>(v, p, t);
    case BasicType::Int32: return encode_whole<std::int32_t>(v, p, t);
    case BasicType::UInt32: return encode_whole<std::uint32_t>(v, p, t);
    case BasicType::Int64: return encode_whole<std::int64_t>(v, p, t);
    case BasicType::UInt64: return encode_whole<std::uint64_t>(v, p, t);
    case BasicType::Char: return encode_whole<std::uint8_t>(v, p, t);
    case BasicType::Bool:
      if (v != 0.0 && v != 1.0) throw std::invalid_argument(number_text(v) + " is not a bool (0 or 1)");
      p[0] = v != 0.0 ? 1 : 0;
      return;
    case BasicType::Float: {
      if (std::isfinite(v) && std::fabs(v) > FLT_MAX) {
        throw std::invalid_argument(number_text(v) + " is outside the range of float");
      }
      const float x = static_cast<float>(v);
      std::memcpy(p, &x, sizeof x);
      return;
    }
    case BasicType::Double: std::memcpy(p, &v, sizeof v); return;
  }
}

InfoValue InfoValue::text(std::string_view s) {
  return InfoValue{BasicType::Char, static_cast<std::uint32_t>(s.size()), std::string(s)};
}
InfoValue InfoValue::of(std::int32_t v) { return scalar(BasicType::Int32, v); }
InfoValue InfoValue::of(std::uint32_t v) { return scalar(BasicType::UInt32, v); }
InfoValue InfoValue::of(std::int64_t v) { return scalar(BasicType::Int64, v); }
InfoValue InfoValue::of(std::uint64_t v) { return scalar(BasicType::UInt64, v); }
InfoValue InfoValue::of(float v) { return scalar(BasicType::Float, v); }
InfoValue InfoValue::of(double v) { return scalar(BasicType::Double, v); }

std::string InfoValue::type_text() const {
  const std::string base(type_name(type));
  return array_size ? base + "[" + std::to_string(*array_size) + "]" : base;
}

double InfoValue::number(std::size_t i) const {
  return decode_number(type, reinterpret_cast<const std::uint8_t*>(bytes.data()) + i * type_size(type));
}

std::int64_t InfoValue::integer(std::size_t i) const {
  const auto* p = reinterpret_cast<const std::uint8_t*>(bytes.data()) + i * type_size(type);
  switch (type) {
    case BasicType::Int64: return load<std::int64_t>(p);
    case BasicType::UInt64: return static_cast<std::int64_t>(load<std::uint64_t>(p));
    case BasicType::Float:
    case BasicType::Double: {
      const double x = number(i);
      return std::fabs(x) < 9.2e18 ? static_cast<std::int64_t>(x) : 0;  // NaN, infinities, out of range: 0
    }
    default: return static_cast<std::int64_t>(decode_number(type, p));
  }
}

std::string_view log_level_name(std::uint8_t level) {
  static constexpr std::array<std::string_view, 8> kNames{"EMERGENCY", "ALERT",  "CRITICAL", "ERROR",
                                                          "WARNING",   "NOTICE", "INFO",     "DEBUG"};
  return level >= '0' && level <= '7' ? kNames[level - '0'] : "UNKNOWN";
}

}  // namespace hamr::flightlog
