#pragma once
/// @file field_list.hpp
/// One field list per configuration struct, in the manner of Drake's
/// `Serialize(Archive*)`: a struct's keys, their order and their rules are
/// written once, as a specialisation
///
///   template <> struct FieldList<T> {
///     template <class S, class Visitor>  // S: T or const T
///     static void visit(S& s, Visitor& v) {
///       v.number("noise_density", s.noise_density, Rule::NonNegative);
///       v.whole("confirmation_samples", s.confirmation_samples, 1, 100);
///       v.choice("estimator", s.estimator, kEstimatorNames);
///       v.group("gyroscope", s.gyroscope);  // a struct with its own list
///     }
///   };
///
/// and every visitor follows it: FieldReader reads a YAML map by it (every
/// key optional, the struct's defaults where absent, unknown keys refused),
/// FieldText writes the canonical text of the campaign's plan and summary.
/// A key added to the list is read, fingerprinted and reported alike.
/// Cross-field rules (a key allowed only with another's value) stay with the
/// struct's reader.

#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>

#include "hamr/config/yaml_reader.hpp"
#include "hamr/core/enum_names.hpp"
#include "hamr/core/number.hpp"

namespace hamr::config {

/// The field list of T (specialised per configuration struct, above).
template <class T>
struct FieldList;

/// Visits the fields of s (T or const T) by T's list.
template <class S, class Visitor>
void visit_fields(S& s, Visitor& v) {
  FieldList<std::remove_const_t<S>>::visit(s, v);
}

/// The rule a real-valued field obeys beyond being a finite number within
/// limits::kAnyNumber, with the message a violation gets.
enum class Rule {
  Any,          ///< any number
  NonNegative,  ///< >= 0: "must be non-negative"
  Positive,     ///< within limits::kPositive (YamlMap::positive)
  OpenUnit,     ///< in (0, 1): "must lie in (0, 1)"
};

/// A field whose key is read with Bounds of its own (e.g. a duration in seconds).
struct Bounded {
  Bounds bounds;
};

/// Reads the keys of a field list from one YAML map. Every key is optional
/// (the struct's value stays where it is absent); call done() after the list
/// to refuse the keys it does not name.
class FieldReader {
 public:
  explicit FieldReader(const YamlMap& m) : m_(m) {}

  void number(const std::string& key, double& value, Rule rule) const {
    if (!m_.has(key)) return;
    if (rule == Rule::Positive) {
      value = m_.positive(key);
      return;
    }
    value = m_.number(key);
    if (rule == Rule::NonNegative && value < 0.0) m_.fail(key, "must be non-negative");
    if (rule == Rule::OpenUnit && !(value > 0.0 && value < 1.0)) m_.fail(key, "must lie in (0, 1)");
  }
  void number(const std::string& key, double& value, const Bounded& b) const {
    value = m_.number(key, b.bounds, value);
  }
  template <std::integral I>
  void whole(const std::string& key, I& value, long long lo, long long hi) const {
    value = static_cast<I>(m_.whole(key, lo, hi, static_cast<long long>(value)));
  }
  template <class E, std::size_t N>
  void choice(const std::string& key, E& value, const EnumNames<E, N>& names) const {
    value = m_.choice(key, names, value);
  }
  template <class S>
  void group(const std::string& key, S& value) const {
    if (!m_.has(key)) return;
    const YamlMap nested = m_.map(key);
    FieldReader r(nested);
    visit_fields(value, r);
    r.done();
  }
  void done() const { m_.reject_unknown(); }

 private:
  const YamlMap& m_;
};

/// The canonical text of a field list: its values in list order, numbers in
/// the round-trip syntax of hamr/core/number.hpp, words separated by one
/// space. Named: each top-level value follows its key (a group's key, then
/// its values unnamed); unnamed: the values alone.
class FieldText {
 public:
  explicit FieldText(std::string& out, bool named = false) : out_(out), named_(named) {}

  template <class R>
  void number(std::string_view key, double value, const R&) {
    name(key);
    word(number_text(value));
  }
  template <std::integral I>
  void whole(std::string_view key, I value, long long, long long) {
    name(key);
    word(std::to_string(value));
  }
  template <class E, std::size_t N>
  void choice(std::string_view key, E value, const EnumNames<E, N>& names) {
    name(key);
    word(name_of(names, value));
  }
  template <class S>
  void group(std::string_view key, const S& value) {
    name(key);
    FieldText values(out_);
    visit_fields(value, values);
  }
  /// Appends one word (e.g. a setting's leading words).
  void word(std::string_view w) {
    if (!out_.empty()) out_ += ' ';
    out_ += w;
  }

 private:
  void name(std::string_view key) {
    if (named_) word(key);
  }
  std::string& out_;
  bool named_;
};

/// The canonical text of a struct by its field list (unnamed values).
template <class S>
std::string fields_text(const S& s) {
  std::string out;
  FieldText t(out);
  visit_fields(s, t);
  return out;
}

}  // namespace hamr::config
