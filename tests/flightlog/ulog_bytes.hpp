#pragma once
/// @file ulog_bytes.hpp
/// ULog files byte by byte for the tests: any message, well-formed or not,
/// in any order (the writer only writes valid logs).

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace hamr::test {

/// v as its little-endian bytes.
template <class T>
std::string le(T v) {
  std::string s(sizeof v, '\0');
  std::memcpy(s.data(), &v, sizeof v);
  return s;
}

class UlogBytes {
 public:
  /// The header (version 1, start time), then a flag bits message unless
  /// `flag_bits` is false.
  explicit UlogBytes(bool flag_bits = true, std::uint64_t start_us = 1'000'000) {
    bytes_ = std::string("ULog\x01\x12\x35", 7) + '\x01' + le(start_us);
    if (flag_bits) message('B', std::string(40, '\0'));
  }

  /// One message: msg_size = body size (or `size` when given), type, body.
  UlogBytes& message(char type, std::string_view body, int size = -1) {
    bytes_ += le(static_cast<std::uint16_t>(size < 0 ? body.size() : static_cast<std::size_t>(size)));
    bytes_ += type;
    bytes_ += body;
    return *this;
  }
  UlogBytes& format(std::string_view text) { return message('F', text); }
  UlogBytes& subscribe(std::uint16_t msg_id, std::string_view format, std::uint8_t multi_id = 0) {
    return message('A', std::string(1, static_cast<char>(multi_id)) + le(msg_id) + std::string(format));
  }
  /// A data message: msg_id, then the row.
  UlogBytes& data(std::uint16_t msg_id, std::string_view row) { return message('D', le(msg_id) + std::string(row)); }
  /// key_len, key, value: the body of 'I' and 'P'.
  static std::string key_value(std::string_view key, std::string_view value) {
    return std::string(1, static_cast<char>(key.size())) + std::string(key) + std::string(value);
  }
  UlogBytes& raw(std::string_view b) {
    bytes_ += b;
    return *this;
  }

  const std::string& str() const { return bytes_; }
  std::size_t size() const { return bytes_.size(); }

 private:
  std::string bytes_;
};

}  // namespace hamr::test
