#include "hamr/flightlog/ulog_writer.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "hamr/core/atomic_output.hpp"
#include "hamr/core/input_limits.hpp"
#include "ulog_text.hpp"

namespace hamr::flightlog {
namespace {

using detail::shown;

[[noreturn]] void misuse(const std::string& what) { throw std::invalid_argument("UlogWriter: " + what); }

template <class T>
void put_le(std::string& out, T v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  out.append(b, sizeof v);
}

/// Appends one message: header (size, type) and body.
void put_message(std::string& out, MessageType type, std::string_view body) {
  if (body.size() > kMaxMessageBody) {
    misuse("the " + message_kind(static_cast<std::uint8_t>(type)) + " of " + std::to_string(body.size()) +
           " bytes is longer than the 65535 a ULog message holds");
  }
  put_le(out, static_cast<std::uint16_t>(body.size()));
  out += static_cast<char>(type);
  out += body;
}

/// key_len, "type name", value: the body of 'I', 'M' (after is_continued), 'P', 'Q'.
std::string key_value_body(std::string_view name, const InfoValue& v) {
  if (!is_message_name(name)) misuse("the name " + shown(name) + " is not a valid name ([a-zA-Z0-9_-/])");
  if (v.bytes.size() != v.count() * type_size(v.type)) {
    misuse("the value of " + shown(name) + " has " + std::to_string(v.bytes.size()) + " bytes, its type " +
           v.type_text() + " needs " + std::to_string(v.count() * type_size(v.type)));
  }
  const std::string key = v.type_text() + " " + std::string(name);
  if (key.size() > 255) misuse("the key " + shown(key) + " is longer than 255 bytes");
  std::string body(1, static_cast<char>(key.size()));
  return body.append(key).append(v.bytes);
}

InfoValue param_info(const ParamValue& v) {
  return std::holds_alternative<std::int32_t>(v) ? InfoValue::of(std::get<std::int32_t>(v))
                                                 : InfoValue::of(std::get<float>(v));
}

}  // namespace

// ---- Row ---------------------------------------------------------------------

Row& Row::set(FieldRef f, double v) {
  if (f.offset + type_size(f.type) > bytes_.size())
    misuse("a field outside the row of msg_id " + std::to_string(msg_id_));
  try {
    encode_number(f.type, v, bytes_.data() + f.offset);
  } catch (const std::invalid_argument& e) {
    misuse(std::string(e.what()) + " (msg_id " + std::to_string(msg_id_) + ", byte " + std::to_string(f.offset) + ")");
  }
  return *this;
}

Row& Row::set_uint(FieldRef f, std::uint64_t v) {
  if (f.offset + type_size(f.type) > bytes_.size())
    misuse("a field outside the row of msg_id " + std::to_string(msg_id_));
  if (f.type == BasicType::UInt64 || (f.type == BasicType::Int64 && v <= std::uint64_t{INT64_MAX})) {
    std::memcpy(bytes_.data() + f.offset, &v, sizeof v);
    return *this;
  }
  if (v >= (std::uint64_t{1} << 53)) {
    misuse(std::to_string(v) + " is outside the range of " + std::string(type_name(f.type)) + " (msg_id " +
           std::to_string(msg_id_) + ", byte " + std::to_string(f.offset) + ")");
  }
  return set(f, static_cast<double>(v));  // exact below 2^53; set() checks the type's range
}

// ---- Writer ------------------------------------------------------------------

struct UlogWriter::State {
  struct Subscription {
    std::shared_ptr<const Layouts> layouts;
    int format;
    std::uint32_t row_size;
    std::uint32_t timestamp;
    std::vector<Column> values;  ///< every column but the timestamp
  };
  std::uint64_t start_time_us = 0;
  std::vector<Format> formats;
  std::shared_ptr<const Layouts> layouts = std::make_shared<const Layouts>(std::vector<Format>{});
  std::string definitions;  ///< F, I, M, P, Q
  std::string data;         ///< the data section
  bool default_parameters = false;
  bool data_section = false;                ///< a subscription or logged string was written: the data section has begun
  std::vector<Subscription> subscriptions;  ///< index = msg_id
  std::set<std::pair<int, std::uint8_t>> instances;
  std::vector<std::uint8_t> scratch;  ///< a row being encoded

  const Subscription& subscription(std::uint16_t msg_id) const {
    if (msg_id >= subscriptions.size()) misuse("msg_id " + std::to_string(msg_id) + " is not subscribed");
    return subscriptions[msg_id];
  }
};

UlogWriter::UlogWriter(std::uint64_t start_time_us) : s_(std::make_unique<State>()) {
  s_->start_time_us = start_time_us;
}
UlogWriter::~UlogWriter() = default;
UlogWriter::UlogWriter(UlogWriter&&) noexcept = default;
UlogWriter& UlogWriter::operator=(UlogWriter&&) noexcept = default;

void UlogWriter::add_format(const Format& format) {
  std::vector<Format> formats = s_->formats;
  formats.push_back(format);
  auto layouts = std::make_shared<const Layouts>(formats);  // throws FormatError
  const std::string text = format_text(format);
  put_message(s_->definitions, MessageType::Format, text);
  s_->formats = std::move(formats);
  s_->layouts = std::move(layouts);
}

void UlogWriter::add_info(std::string_view name, std::string_view text) { add_info(name, InfoValue::text(text)); }

void UlogWriter::add_info(std::string_view name, const InfoValue& value) {
  put_message(s_->definitions, MessageType::Info, key_value_body(name, value));
}

void UlogWriter::add_multi_info(std::string_view name, const InfoValue& value, bool continued) {
  put_message(s_->definitions, MessageType::MultiInfo,
              std::string(1, continued ? '\1' : '\0') + key_value_body(name, value));
}

void UlogWriter::add_parameter(std::string_view name, ParamValue value) {
  put_message(s_->definitions, MessageType::Parameter, key_value_body(name, param_info(value)));
}

void UlogWriter::add_default_parameter(std::string_view name, ParamValue value, std::uint8_t types) {
  if (types == 0) misuse("default parameter " + shown(name) + " needs a default type (bit 0 or 1)");
  put_message(s_->definitions, MessageType::DefaultParameter,
              std::string(1, static_cast<char>(types)) + key_value_body(name, param_info(value)));
  s_->default_parameters = true;
}

std::uint16_t UlogWriter::subscribe(std::string_view format, std::uint8_t multi_id) {
  const int index = s_->layouts->find(format);
  if (index < 0) misuse("no format " + shown(format) + " to subscribe");
  const FormatLayout& layout = (*s_->layouts)[static_cast<std::size_t>(index)];
  if (!layout.timestamp) misuse("format " + shown(format) + " has no 'uint64_t timestamp' field");
  if (layout.logged_size + 2 > kMaxMessageBody) misuse("format " + shown(format) + " is too large for a data message");
  if (s_->subscriptions.size() >= limits::kMaxUlogSubscriptions) misuse("too many subscriptions");
  if (!s_->instances.emplace(index, multi_id).second) {
    misuse("format " + shown(format) + " with multi_id " + std::to_string(multi_id) + " is subscribed already");
  }
  const auto msg_id = static_cast<std::uint16_t>(s_->subscriptions.size());
  State::Subscription sub{s_->layouts, index, layout.logged_size, *layout.timestamp, {}};
  for (Column& c : s_->layouts->columns(index)) {
    if (c.field.offset != *layout.timestamp) sub.values.push_back(std::move(c));
  }
  s_->subscriptions.push_back(std::move(sub));
  std::string body(1, static_cast<char>(multi_id));
  put_le(body, msg_id);
  put_message(s_->data, MessageType::Subscription, body.append(format));
  s_->data_section = true;
  return msg_id;
}

Row UlogWriter::row(std::uint16_t msg_id) const {
  const State::Subscription& sub = s_->subscription(msg_id);
  return Row(sub.layouts, sub.format, msg_id, sub.row_size);
}

std::vector<Column> UlogWriter::value_columns(std::uint16_t msg_id) const { return s_->subscription(msg_id).values; }

void UlogWriter::append(const Row& row) {
  const State::Subscription& sub = s_->subscription(row.msg_id());
  if (row.format_ != sub.format || row.bytes_.size() != sub.row_size) {
    misuse("the row is not a row of msg_id " + std::to_string(row.msg_id()));
  }
  std::string body;
  put_le(body, row.msg_id());
  body.append(reinterpret_cast<const char*>(row.bytes_.data()), row.bytes_.size());
  put_message(s_->data, MessageType::Data, body);
}

void UlogWriter::append(std::uint16_t msg_id, std::uint64_t timestamp_us, std::span<const double> values) {
  const State::Subscription& sub = s_->subscription(msg_id);
  if (values.size() != sub.values.size()) {
    misuse("msg_id " + std::to_string(msg_id) + " (" + shown((*sub.layouts)[sub.format].name) + ") takes " +
           std::to_string(sub.values.size()) + " values besides the timestamp, got " + std::to_string(values.size()));
  }
  std::vector<std::uint8_t>& row = s_->scratch;
  row.assign(sub.row_size + 2, 0);
  std::memcpy(row.data(), &msg_id, 2);
  std::memcpy(row.data() + 2 + sub.timestamp, &timestamp_us, 8);
  for (std::size_t k = 0; k < values.size(); ++k) {
    try {
      encode_number(sub.values[k].field.type, values[k], row.data() + 2 + sub.values[k].field.offset);
    } catch (const std::invalid_argument& e) {
      misuse(sub.values[k].name + ": " + e.what());
    }
  }
  put_message(s_->data, MessageType::Data, std::string_view(reinterpret_cast<const char*>(row.data()), row.size()));
}

void UlogWriter::log(LogLevel level, std::uint64_t time_us, std::string_view text, std::optional<std::uint16_t> tag) {
  std::string body(1, static_cast<char>(level));
  if (tag) put_le(body, *tag);
  put_le(body, time_us);
  put_message(s_->data, tag ? MessageType::TaggedLogging : MessageType::Logging, body.append(text));
  s_->data_section = true;
}

void UlogWriter::change_parameter(std::string_view name, ParamValue value) {
  // Before the first subscription or logged string a 'P' message is an initial value.
  if (!s_->data_section) misuse("a parameter change needs a subscription or logged string before it");
  put_message(s_->data, MessageType::Parameter, key_value_body(name, param_info(value)));
}

void UlogWriter::dropout(std::uint16_t duration_ms) {
  std::string body;
  put_le(body, duration_ms);
  put_message(s_->data, MessageType::Dropout, body);
}

void UlogWriter::sync() {
  put_message(s_->data, MessageType::Sync, std::string_view(reinterpret_cast<const char*>(kSyncMagic.data()), 8));
}

std::string UlogWriter::bytes() const {
  std::string out(reinterpret_cast<const char*>(kMagic.data()), kMagic.size());
  out += static_cast<char>(kFileVersion);
  put_le(out, s_->start_time_us);
  std::string flags(kFlagBitsSize, '\0');
  flags[0] = s_->default_parameters ? static_cast<char>(kCompatDefaultParameters) : '\0';
  put_message(out, MessageType::FlagBits, flags);
  out.reserve(out.size() + s_->definitions.size() + s_->data.size());
  return out.append(s_->definitions).append(s_->data);
}

void UlogWriter::stage(AtomicOutput& out, const std::filesystem::path& relative) const { out.write(relative, bytes()); }

void UlogWriter::save(const std::filesystem::path& file) const {
  AtomicOutput out(file.has_parent_path() ? file.parent_path() : std::filesystem::path("."));
  stage(out, file.filename());
  out.commit();
}

}  // namespace hamr::flightlog
