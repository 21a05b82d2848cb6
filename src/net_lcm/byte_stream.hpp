// Little-endian fixed-width fields for the wire codec. The reader never trusts a count: it
// checks that the bytes left can hold that many elements before anything is allocated, so a
// forged length costs nothing. After the first failure every read fails, and `error()` names
// the field that failed.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

namespace bdpgo::net_lcm {

static_assert(std::endian::native == std::endian::little, "the wire format is little-endian");

class ByteWriter {
 public:
  template <typename T>
  void Put(T value) {
    static_assert(std::is_arithmetic_v<T>);
    const auto* raw = reinterpret_cast<const std::uint8_t*>(&value);
    bytes_.insert(bytes_.end(), raw, raw + sizeof(T));
  }
  void PutCount(std::size_t count) { Put(static_cast<std::uint32_t>(count)); }
  [[nodiscard]] std::vector<std::uint8_t> Take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  template <typename T>
  bool Get(T* value, const char* field) {
    static_assert(std::is_arithmetic_v<T>);
    if (!Need(sizeof(T), field)) return false;
    std::memcpy(value, bytes_.data() + position_, sizeof(T));
    position_ += sizeof(T);
    return true;
  }
  // A count of elements that each take at least `element_bytes` on the wire.
  bool GetCount(std::size_t* count, std::size_t element_bytes, const char* field) {
    std::uint32_t value = 0;
    if (!Get(&value, field)) return false;
    if (static_cast<std::uint64_t>(value) * element_bytes > remaining()) {
      return Fail(fmt::format(
          "{}: {} elements do not fit in the {} bytes left", field, value, remaining()));
    }
    *count = value;
    return true;
  }
  [[nodiscard]] bool ok() const { return error_.empty(); }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] std::size_t remaining() const { return bytes_.size() - position_; }
  // Call when the message is read: bytes left over are an error too.
  bool Finish(const char* what) {
    if (ok() && remaining() != 0) Fail(fmt::format("{}: {} bytes left over", what, remaining()));
    return ok();
  }
  bool Fail(std::string error) {
    if (ok()) error_ = std::move(error);
    position_ = bytes_.size();
    return false;
  }

 private:
  bool Need(std::size_t size, const char* field) {
    if (!ok()) return false;
    if (size <= remaining()) return true;
    return Fail(fmt::format("{}: the message ends early", field));
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t position_ = 0;
  std::string error_;
};

}  // namespace bdpgo::net_lcm
