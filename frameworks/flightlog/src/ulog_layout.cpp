#include "hamr/flightlog/ulog_layout.hpp"

#include <algorithm>
#include <charconv>
#include <unordered_set>

#include "hamr/core/input_limits.hpp"
#include "ulog_text.hpp"

namespace hamr::flightlog {
namespace {

using detail::shown;

std::string format_element(const Format& f) { return "format " + shown(f.name); }

void check_name(std::string_view name, bool message, const std::string& element, const char* what) {
  if (!(message ? is_message_name(name) : is_field_name(name))) {
    throw FormatError(element, std::string("the ") + what + " " + shown(name) + " is not a valid name (" +
                                   (message ? "[a-zA-Z0-9_-/]" : "[a-zA-Z0-9_]") + ", not empty)");
  }
  if (name.size() > limits::kMaxUlogName) {
    throw FormatError(element, std::string("the ") + what + " " + shown(name) + " is longer than the limit of " +
                                   std::to_string(limits::kMaxUlogName) + " bytes");
  }
}

/// "control[11]" for an array of 12.
std::string name_of_last(std::string_view name, std::uint32_t count) {
  return std::string(name) + "[" + std::to_string(count - 1) + "]";
}

enum class State : std::uint8_t { Unvisited, Active, Done };

/// Depth-first resolution of the formats: a format's nested formats are
/// resolved before it, the stack of active formats finds cycles and depth.
class Resolver {
 public:
  Resolver(const std::vector<Format>& formats, const std::unordered_map<std::string, int>& index,
           std::vector<FormatLayout>& out)
      : formats_(formats), index_(index), out_(out), state_(formats.size(), State::Unvisited) {}

  void visit(int i) {
    if (state_[i] == State::Done) return;
    if (state_[i] == State::Active) {
      throw FormatError(format_element(formats_[i]), "includes itself (" + chain(i) + ")");
    }
    if (stack_.size() >= limits::kMaxUlogNesting) {
      throw FormatError(
          format_element(formats_[stack_.front()]),
          "nests formats more than " + std::to_string(limits::kMaxUlogNesting) + " levels deep (" + chain(i) + ")");
    }
    state_[i] = State::Active;
    stack_.push_back(i);
    out_[i] = layout(formats_[i]);
    stack_.pop_back();
    state_[i] = State::Done;
  }

 private:
  /// "A -> B -> A": the active formats from the first `i` (or all) to i.
  std::string chain(int i) const {
    auto from = std::find(stack_.begin(), stack_.end(), i);
    if (from == stack_.end()) from = stack_.begin();
    std::string text;
    for (auto it = from; it != stack_.end(); ++it) text += formats_[*it].name + " -> ";
    return printable(text + formats_[i].name);
  }

  FormatLayout layout(const Format& f) {
    const std::string element = format_element(f);
    if (f.fields.empty()) throw FormatError(element, "has no fields");
    if (f.fields.size() > limits::kMaxUlogFields) {
      throw FormatError(element, "has " + std::to_string(f.fields.size()) + " fields, more than the limit of " +
                                     std::to_string(limits::kMaxUlogFields));
    }
    FormatLayout L;
    L.name = f.name;
    std::unordered_set<std::string_view> names;
    std::uint32_t offset = 0;
    for (const Field& field : f.fields) {
      const std::string field_element = element + ", field " + shown(field.name);
      check_name(field.name, false, field_element, "field name");
      if (!names.insert(field.name).second) throw FormatError(field_element, "appears twice");
      if (field.array_size > kMaxMessageBody) {
        throw FormatError(field_element, "has the array size " + std::to_string(field.array_size) +
                                             ", more than the 65535 bytes of a message");
      }
      FieldLayout fl;
      fl.name = field.name;
      fl.count = field.array_size;
      fl.padding = field.is_padding();
      if (const auto basic = basic_type(field.type)) {
        fl.type = *basic;
        fl.element_size = static_cast<std::uint32_t>(type_size(*basic));
      } else {
        const auto it = index_.find(field.type);
        if (it == index_.end()) throw FormatError(field_element, "has the unknown type " + shown(field.type));
        visit(it->second);
        fl.nested = it->second;
        fl.element_size = out_[it->second].size;
      }
      const std::uint64_t bytes = std::uint64_t{std::max<std::uint32_t>(fl.count, 1)} * fl.element_size;
      if (offset + bytes > kMaxMessageBody) {
        throw FormatError(
            element, "is larger than 65535 bytes, the most a ULog message holds (at field " + shown(field.name) + ")");
      }
      fl.offset = offset;
      offset += static_cast<std::uint32_t>(bytes);
      if (!fl.padding) L.logged_size = offset;
      if (field.name == "timestamp") {
        if (fl.nested < 0 && fl.type == BasicType::UInt64 && fl.count == 0) {
          L.timestamp = fl.offset;
        } else {
          L.bad_timestamp = true;
        }
      }
      L.fields.push_back(std::move(fl));
    }
    L.size = offset;
    return L;
  }

  const std::vector<Format>& formats_;
  const std::unordered_map<std::string, int>& index_;
  std::vector<FormatLayout>& out_;
  std::vector<State> state_;
  std::vector<int> stack_;
};

}  // namespace

Layouts::Layouts(std::vector<Format> formats) : formats_(std::move(formats)) {
  if (formats_.size() > limits::kMaxUlogFormats) {
    throw FormatError("formats",
                      "the log defines more than the limit of " + std::to_string(limits::kMaxUlogFormats) + " formats");
  }
  std::size_t fields = 0;
  for (const Format& f : formats_) fields += f.fields.size();
  if (fields > limits::kMaxUlogFieldsTotal) {
    throw FormatError("formats", "the formats have more than the limit of " +
                                     std::to_string(limits::kMaxUlogFieldsTotal) + " fields together");
  }
  for (std::size_t i = 0; i < formats_.size(); ++i) {
    const Format& f = formats_[i];
    check_name(f.name, true, format_element(f), "format name");
    if (basic_type(f.name)) throw FormatError(format_element(f), "has the name of a basic type");
    if (!index_.emplace(f.name, static_cast<int>(i)).second) throw FormatError(format_element(f), "is defined twice");
  }
  layouts_.resize(formats_.size());
  Resolver resolver(formats_, index_, layouts_);
  for (std::size_t i = 0; i < formats_.size(); ++i) resolver.visit(static_cast<int>(i));
}

int Layouts::find(std::string_view name) const {
  const auto it = index_.find(std::string(name));
  return it == index_.end() ? -1 : it->second;
}

FieldRef Layouts::field(int format, std::string_view path) const {
  const auto fail = [&](const std::string& problem) -> FieldRef {
    throw std::out_of_range("field " + shown(path) + " of " + shown(layouts_[format].name) + ": " + problem);
  };
  int fmt = format;
  std::uint32_t base = 0;
  std::string_view rest = path;
  for (;;) {
    const std::string_view name = rest.substr(0, rest.find_first_of(".["));
    const auto& fields = layouts_[fmt].fields;
    const auto it = std::find_if(fields.begin(), fields.end(), [&](const FieldLayout& f) { return f.name == name; });
    if (it == fields.end()) return fail(shown(layouts_[fmt].name) + " has no field " + shown(name));
    if (it->padding) return fail(shown(name) + " is padding");
    rest.remove_prefix(name.size());
    std::uint32_t index = 0;
    if (it->count > 0) {
      const std::size_t close = rest.find(']');
      const char* first = rest.data() + 1;
      const char* last = rest.data() + (close == std::string_view::npos ? 0 : close);
      if (!rest.starts_with('[') || close == std::string_view::npos ||
          std::from_chars(first, last, index).ptr != last || last == first || index >= it->count) {
        return fail(shown(name) + " is an array of " + std::to_string(it->count) + ": name an element, " +
                    shown(std::string(name) + "[0]") + " to " + shown(name_of_last(name, it->count)));
      }
      rest.remove_prefix(close + 1);
    } else if (rest.starts_with('[')) {
      return fail(shown(name) + " is not an array");
    }
    base += it->offset + index * it->element_size;
    if (it->nested < 0) {
      if (!rest.empty()) return fail(shown(name) + " is a " + std::string(type_name(it->type)) + ", not a format");
      return FieldRef{it->type, base};
    }
    if (!rest.starts_with('.')) {
      return fail(shown(name) + " is a nested " + shown(layouts_[it->nested].name) + ": name one of its fields");
    }
    rest.remove_prefix(1);
    fmt = it->nested;
  }
}

std::vector<Column> Layouts::columns(int format) const {
  std::vector<Column> out;
  append_columns(format, "", 0, layouts_[format].logged_size, out);
  return out;
}

void Layouts::append_columns(int format, const std::string& prefix, std::uint32_t base, std::uint32_t end,
                             std::vector<Column>& out) const {
  for (const FieldLayout& f : layouts_[format].fields) {
    if (f.padding) continue;
    if (f.offset >= end) break;
    for (std::uint32_t k = 0; k < std::max<std::uint32_t>(f.count, 1); ++k) {
      const std::string name = prefix + f.name + (f.count > 0 ? "[" + std::to_string(k) + "]" : "");
      const std::uint32_t at = base + f.offset + k * f.element_size;
      if (f.nested >= 0) {
        append_columns(f.nested, name + ".", at, layouts_[f.nested].size, out);
      } else {
        out.push_back(Column{name, FieldRef{f.type, at}});
      }
    }
  }
}

}  // namespace hamr::flightlog
