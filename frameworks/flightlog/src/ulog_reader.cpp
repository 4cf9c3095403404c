#include "hamr/flightlog/ulog_reader.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <utility>

#include "hamr/core/error.hpp"
#include "hamr/core/input_file.hpp"
#include "hamr/core/input_limits.hpp"
#include "ulog_text.hpp"

namespace hamr::flightlog {
namespace {

using detail::shown;

/// "N" for N, as std::to_string, for the messages below.
std::string num(std::uint64_t n) { return std::to_string(n); }

/// The reader: one pass over the bytes (see ulog_reader.hpp).
class Reader {
 public:
  Reader(std::string_view bytes, const std::string& name, const ReadOptions& options)
      : p_(reinterpret_cast<const std::uint8_t*>(bytes.data())), size_(bytes.size()), options_(options) {
    log_.file = name;
  }

  FlightLog run() {
    read_header();
    const std::vector<std::size_t> ends = segment_ends();
    std::size_t pos = kHeaderSize;
    for (std::size_t s = 0; s < ends.size(); ++s) {
      read_segment(pos, ends[s], s + 1 == ends.size());
      if (s + 1 < ends.size() && !in_data_) {
        fail("flag bits", "the appended offset " + num(ends[s]) + " lies inside the definitions section");
      }
      pos = ends[s];
    }
    if (!in_data_) finish_definitions();
    log_.last_time_us = std::max(log_.start_time_us, last_time_);
    return std::move(log_);
  }

 private:
  // ---- Errors ------------------------------------------------------------

  [[noreturn]] void fail(const std::string& element, const std::string& problem) const {
    throw InputError(log_.file, element, problem);
  }
  /// The element of the message at `at`: "data message at byte 1234".
  std::string element(std::size_t at, std::uint8_t type) const { return message_kind(type) + " at byte " + num(at); }
  [[noreturn]] void bad(std::size_t at, std::uint8_t type, const std::string& problem) const {
    fail(element(at, type), problem);
  }
  void count_within(std::size_t at, std::uint8_t type, std::size_t count, std::size_t limit, const char* what) const {
    if (count >= limit) bad(at, type, std::string("the log has more ") + what + " than the limit of " + num(limit));
  }

  // ---- Header and flag bits ----------------------------------------------

  void read_header() {
    if (size_ < kHeaderSize) {
      fail("header", "the file has " + num(size_) + " bytes, fewer than the 16 of a ULog header");
    }
    if (!std::equal(kMagic.begin(), kMagic.end(), p_)) {
      fail("header", "is not a ULog file (it does not start with 'ULog' 01 12 35)");
    }
    log_.version = p_[7];
    log_.start_time_us = load<std::uint64_t>(p_ + 8);
  }

  /// Where the data sections end: at each appended offset, then the file's end.
  std::vector<std::size_t> segment_ends() {
    std::vector<std::size_t> ends;
    if (size_ >= kHeaderSize + kMessageHeaderSize && p_[kHeaderSize + 2] == 'B') {
      const std::size_t body = load<std::uint16_t>(p_ + kHeaderSize);
      const std::uint8_t* b = p_ + kHeaderSize + kMessageHeaderSize;
      if (body < kFlagBitsSize) fail("flag bits", "has " + num(body) + " bytes, fewer than the 40 it needs");
      if (kHeaderSize + kMessageHeaderSize + body > size_) fail("flag bits", "runs past the end of the file");
      FlagBits flags;
      std::copy_n(b, 8, flags.compat.begin());
      std::copy_n(b + 8, 8, flags.incompat.begin());
      for (std::size_t k = 0; k < 3; ++k) flags.appended_offsets[k] = load<std::uint64_t>(b + 16 + 8 * k);
      check_incompat(flags);
      if (flags.incompat[0] & kIncompatDataAppended) {
        std::uint64_t previous = kHeaderSize + kMessageHeaderSize + body;
        bool zero_seen = false;
        for (std::uint64_t offset : flags.appended_offsets) {
          if (offset == 0) {
            zero_seen = true;
            continue;
          }
          if (zero_seen) fail("flag bits", "a non-zero appended offset follows a zero one");
          if (offset < previous || offset > size_) {
            fail("flag bits", "the appended offset " + num(offset) + " does not lie after " + num(previous) +
                                  " and within the file (" + num(size_) + " bytes)");
          }
          ends.push_back(static_cast<std::size_t>(offset));
          previous = offset;
        }
      }
      log_.flag_bits = flags;
    }
    ends.push_back(size_);
    return ends;
  }

  void check_incompat(const FlagBits& flags) const {
    for (std::size_t k = 0; k < flags.incompat.size(); ++k) {
      const std::uint8_t unknown = k == 0 ? flags.incompat[0] & ~kIncompatDataAppended : flags.incompat[k];
      if (unknown != 0) {
        char text[8];
        std::snprintf(text, sizeof text, "0x%02x", unknown);
        fail("flag bits", "incompat_flags[" + num(k) + "] has the unknown bits " + text +
                              ": the log uses a ULog feature this reader does not know");
      }
    }
  }

  // ---- Messages ----------------------------------------------------------

  /// Reads the messages in [pos, end); `last`: end is the end of the file.
  void read_segment(std::size_t pos, std::size_t end, bool last) {
    while (pos < end) {
      const std::size_t body = end - pos >= kMessageHeaderSize ? load<std::uint16_t>(p_ + pos) : 0;
      if (end - pos < kMessageHeaderSize || pos + kMessageHeaderSize + body > end) {
        const std::size_t missing =
            (end - pos < kMessageHeaderSize ? kMessageHeaderSize : kMessageHeaderSize + body) - (end - pos);
        if (last && (!in_data_ || !options_.allow_cut_end)) {
          fail("message at byte " + num(pos), "runs " + num(missing) + " bytes past the end of the file (" +
                                                  num(size_) + " bytes): the log is cut" +
                                                  (in_data_ ? "" : " in its definitions section"));
        }
        if (last) {
          log_.cut_end = CutEnd{pos, missing};
        } else {
          ++log_.skipped.cut_at_append;
        }
        return;
      }
      const std::uint8_t type = p_[pos + 2];
      const std::uint8_t* b = p_ + pos + kMessageHeaderSize;
      if (type == 'D') {
        data(pos, b, body);
      } else {
        message(pos, type, std::string_view(reinterpret_cast<const char*>(b), body));
      }
      pos += kMessageHeaderSize + body;
    }
  }

  /// A data message: the hot path.
  void data(std::size_t at, const std::uint8_t* b, std::size_t body) {
    if (body < 2) bad(at, 'D', "has " + num(body) + " bytes, fewer than the 2 of its msg_id");
    const std::int32_t index = by_msg_id_[load<std::uint16_t>(b)];
    if (index < 0) {
      ++log_.skipped.unknown_msg_id;
      return;
    }
    Topic& topic = log_.subscriptions[static_cast<std::size_t>(index)];
    const FormatLayout& layout = (*log_.layouts)[static_cast<std::size_t>(formats_of_[index])];
    const std::size_t row = body - 2;
    if (row < layout.logged_size || row > layout.size) {
      bad(at, 'D',
          "has a row of " + num(row) + " bytes for msg_id " + num(topic.msg_id()) + " (" + shown(topic.name()) +
              "), whose format has " + num(layout.logged_size) +
              (layout.logged_size == layout.size ? "" : " to " + num(layout.size)));
    }
    const std::uint64_t t = load<std::uint64_t>(b + 2 + *layout.timestamp);
    topic.append(b + 2, t);
    last_time_ = std::max(last_time_, t);
  }

  void message(std::size_t at, std::uint8_t type, std::string_view b) {
    switch (static_cast<MessageType>(type)) {
      case MessageType::FlagBits:
        if (at != kHeaderSize) bad(at, type, "is not the first message");
        return;  // read by segment_ends()
      case MessageType::Format:
        if (in_data_) {
          ++log_.skipped.ignored;
        } else {
          format(at, b);
        }
        return;
      case MessageType::Info: {
        auto [name, value] = key_value(at, type, b);
        if (!log_.info.contains(name)) count_within(at, type, info_entries_++, limits::kMaxUlogInfo, "info entries");
        log_.info.insert_or_assign(std::string(name), std::move(value));
        return;
      }
      case MessageType::MultiInfo: {
        if (b.empty()) bad(at, type, "is empty");
        auto [name, value] = key_value(at, type, b.substr(1));
        count_within(at, type, info_entries_++, limits::kMaxUlogInfo, "info entries");
        auto& lists = log_.multi_info[std::string(name)];
        if (b[0] == 0 || lists.empty()) lists.emplace_back();
        lists.back().push_back(std::move(value));
        return;
      }
      case MessageType::Parameter: return parameter(at, type, b);
      case MessageType::DefaultParameter: return default_parameter(at, type, b);
      case MessageType::Subscription: return subscription(at, b);
      case MessageType::Logging:
      case MessageType::TaggedLogging: return logged_string(at, type, b);
      case MessageType::Dropout:
        if (b.size() < 2) bad(at, type, "has " + num(b.size()) + " bytes, fewer than the 2 of its duration");
        count_within(at, type, log_.dropouts.size(), limits::kMaxUlogEvents, "dropouts");
        log_.dropouts.push_back(Dropout{last_time_, load<std::uint16_t>(bytes(b))});
        return;
      case MessageType::Sync: ++log_.sync_messages; return;
      case MessageType::Unsubscription: ++log_.skipped.ignored; return;
      case MessageType::Data: return;  // handled by data()
    }
    ++log_.skipped.unknown_type;
  }

  static const std::uint8_t* bytes(std::string_view b) { return reinterpret_cast<const std::uint8_t*>(b.data()); }

  void format(std::size_t at, std::string_view text) {
    count_within(at, 'F', formats_.size(), limits::kMaxUlogFormats, "formats");
    try {
      formats_.push_back(parse_format(text));
    } catch (const FormatError& e) {
      fail(e.element(), e.problem());
    }
    fields_ += formats_.back().fields.size();
    if (fields_ > limits::kMaxUlogFieldsTotal) {
      bad(at, 'F', "the formats have more than the limit of " + num(limits::kMaxUlogFieldsTotal) + " fields together");
    }
  }

  /// key_len, "type name", value: an info, multi-info or parameter body.
  std::pair<std::string_view, InfoValue> key_value(std::size_t at, std::uint8_t type, std::string_view b) const {
    if (b.empty()) bad(at, type, "is empty");
    const std::size_t key_len = static_cast<std::uint8_t>(b[0]);
    if (1 + key_len > b.size()) {
      bad(at, type, "has a key of " + num(key_len) + " bytes in a body of " + num(b.size()));
    }
    const std::string_view key = b.substr(1, key_len), value = b.substr(1 + key_len);
    const std::size_t space = key.find(' ');
    const std::string_view name = space == std::string_view::npos ? std::string_view{} : key.substr(space + 1);
    if (!is_message_name(name)) bad(at, type, "the key " + shown(key) + " is not 'type name' ([a-zA-Z0-9_-/])");
    const auto split = parse_type_text(key.substr(0, space));
    const auto basic = split ? basic_type(split->type) : std::nullopt;
    if (!basic) bad(at, type, "the key " + shown(key) + " does not have a basic type (with an array size up to 65535)");
    InfoValue v{*basic, split->array_size, std::string(value)};
    if (value.size() != v.count() * type_size(*basic)) {
      bad(at, type,
          "the value of " + shown(key) + " has " + num(value.size()) + " bytes, its type needs " +
              num(v.count() * type_size(*basic)));
    }
    return {name, std::move(v)};
  }

  ParamValue param_value(std::size_t at, std::uint8_t type, std::string_view name, const InfoValue& v) const {
    if (!v.array_size && v.type == BasicType::Int32) return load<std::int32_t>(bytes(v.bytes));
    if (!v.array_size && v.type == BasicType::Float) return load<float>(bytes(v.bytes));
    bad(at, type, "parameter " + shown(name) + " has the type " + v.type_text() + ", not int32_t or float");
  }

  void parameter(std::size_t at, std::uint8_t type, std::string_view b) {
    const auto [name, v] = key_value(at, type, b);
    const ParamValue value = param_value(at, type, name, v);
    if (in_data_) {
      count_within(at, type, log_.parameter_changes.size(), limits::kMaxUlogEvents, "parameter changes");
      log_.parameter_changes.push_back(ParameterChange{last_time_, std::string(name), value});
    } else {
      if (!log_.parameters.contains(name)) {
        count_within(at, type, log_.parameters.size(), limits::kMaxUlogParameters, "parameters");
      }
      log_.parameters.insert_or_assign(std::string(name), value);
    }
  }

  void default_parameter(std::size_t at, std::uint8_t type, std::string_view b) {
    if (b.empty()) bad(at, type, "is empty");
    const std::uint8_t types = static_cast<std::uint8_t>(b[0]);
    if (types == 0) bad(at, type, "has no default type set (bit 0: system, bit 1: configuration)");
    const auto [name, v] = key_value(at, type, b.substr(1));
    const ParamValue value = param_value(at, type, name, v);
    DefaultParameters& d = log_.default_parameters;
    for (auto* map : {(types & 1) ? &d.system : nullptr, (types & 2) ? &d.configuration : nullptr}) {
      if (map == nullptr) continue;
      if (!map->contains(name)) count_within(at, type, map->size(), limits::kMaxUlogParameters, "default parameters");
      map->insert_or_assign(std::string(name), value);
    }
  }

  void subscription(std::size_t at, std::string_view b) {
    if (!in_data_) finish_definitions();
    if (b.size() < 3) bad(at, 'A', "has " + num(b.size()) + " bytes, fewer than the 3 of multi_id and msg_id");
    const std::uint8_t multi_id = bytes(b)[0];
    const std::uint16_t msg_id = load<std::uint16_t>(bytes(b) + 1);
    const std::string_view name = b.substr(3);
    const int format = log_.layouts->find(name);
    if (format < 0) bad(at, 'A', "msg_id " + num(msg_id) + " subscribes to the unknown format " + shown(name));
    const FormatLayout& layout = (*log_.layouts)[static_cast<std::size_t>(format)];
    if (!layout.timestamp) {
      bad(at, 'A',
          "format " + shown(name) + " has no 'uint64_t timestamp' field" +
              (layout.bad_timestamp ? " (its timestamp is not a uint64_t)" : ""));
    }
    if (by_msg_id_[msg_id] >= 0) {
      const Topic& other = log_.subscriptions[static_cast<std::size_t>(by_msg_id_[msg_id])];
      bad(at, 'A',
          "msg_id " + num(msg_id) + " is already subscribed (to " + shown(other.name()) + ", multi_id " +
              num(other.multi_id()) + ")");
    }
    if (!instances_.emplace(format, multi_id).second) {
      bad(at, 'A', "format " + shown(name) + " with multi_id " + num(multi_id) + " is subscribed twice");
    }
    count_within(at, 'A', log_.subscriptions.size(), limits::kMaxUlogSubscriptions, "subscriptions");
    by_msg_id_[msg_id] = static_cast<std::int32_t>(log_.subscriptions.size());
    formats_of_.push_back(format);
    log_.subscriptions.emplace_back(log_.layouts, format, msg_id, multi_id);
  }

  void logged_string(std::size_t at, std::uint8_t type, std::string_view b) {
    if (!in_data_) finish_definitions();
    const bool tagged = type == 'C';
    const std::size_t fixed = tagged ? 11 : 9;
    if (b.size() < fixed) bad(at, type, "has " + num(b.size()) + " bytes, fewer than the " + num(fixed) + " it needs");
    count_within(at, type, log_.messages.size(), limits::kMaxUlogEvents, "logged strings");
    LoggedMessage m;
    m.level = bytes(b)[0];
    if (tagged) m.tag = load<std::uint16_t>(bytes(b) + 1);
    m.time_us = load<std::uint64_t>(bytes(b) + (tagged ? 3 : 1));
    m.text = std::string(b.substr(fixed));
    log_.messages.push_back(std::move(m));
  }

  /// The end of the definitions: the formats are resolved (and checked).
  void finish_definitions() {
    try {
      log_.layouts = std::make_shared<const Layouts>(std::move(formats_));
    } catch (const FormatError& e) {
      fail(e.element(), e.problem());
    }
    in_data_ = true;
  }

  const std::uint8_t* p_;
  std::size_t size_;
  ReadOptions options_;
  FlightLog log_;
  bool in_data_ = false;
  std::uint64_t last_time_ = 0;
  std::vector<Format> formats_;  ///< until the end of the definitions
  std::size_t fields_ = 0;
  std::size_t info_entries_ = 0;
  std::vector<std::int32_t> by_msg_id_ = std::vector<std::int32_t>(65536, -1);
  std::vector<int> formats_of_;  ///< the format of each subscription
  std::set<std::pair<int, std::uint8_t>> instances_;
};

}  // namespace

Topic::Topic(std::shared_ptr<const Layouts> layouts, int format, std::uint16_t msg_id, std::uint8_t multi_id)
    : layouts_(std::move(layouts)),
      format_(format),
      msg_id_(msg_id),
      multi_id_(multi_id),
      row_size_((*layouts_)[static_cast<std::size_t>(format)].logged_size) {}

std::vector<double> Topic::column(FieldRef f) const {
  if (f.offset + type_size(f.type) > row_size_) throw std::out_of_range("field beyond the logged row of " + name());
  std::vector<double> out(size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = decode_number(f.type, rows_.data() + i * row_size_ + f.offset);
  return out;
}

const std::vector<Format>& FlightLog::formats() const {
  static const std::vector<Format> none;
  return layouts ? layouts->formats() : none;
}

const Topic* FlightLog::find_topic(std::string_view name, std::uint8_t multi_id) const {
  for (const Topic& t : subscriptions) {
    if (t.name() == name && t.multi_id() == multi_id) return &t;
  }
  return nullptr;
}

const Topic& FlightLog::topic(std::string_view name, std::uint8_t multi_id) const {
  if (const Topic* t = find_topic(name, multi_id)) return *t;
  throw std::out_of_range(file + ": no topic " + detail::shown(name) + " with multi_id " + std::to_string(multi_id));
}

std::vector<TopicSummary> FlightLog::topics() const {
  std::vector<TopicSummary> out;
  for (const Topic& t : subscriptions) out.push_back(TopicSummary{t.name(), t.multi_id(), t.msg_id(), t.size()});
  return out;
}

std::optional<std::string> FlightLog::info_text(std::string_view key) const {
  const auto it = info.find(key);
  if (it == info.end() || !it->second.is_text()) return std::nullopt;
  return it->second.bytes;
}

FlightLog read_ulog(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  return Reader(bytes, name, options).run();
}

FlightLog read_ulog_file(const std::string& path, const ReadOptions& options) {
  return read_ulog(read_input_file(path, limits::kUlogFile), path, options);
}

}  // namespace hamr::flightlog
