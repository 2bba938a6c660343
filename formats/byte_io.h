// Little-endian byte writing and bounds-checked reading, the base of every binary codec in
// formats/. A ByteReader never reads outside its span: a read past the end records
// "truncated at byte N" once, returns zero, and every later read fails too, so a decoder can
// read a whole record and test ok() once.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace fvss::formats {

class ByteWriter {
 public:
  void reserve(std::size_t total) { bytes_.reserve(total); }
  void u8(std::uint8_t value) { bytes_.push_back(value); }
  void u16(std::uint16_t value) { put(value); }
  void u32(std::uint32_t value) { put(value); }
  void u64(std::uint64_t value) { put(value); }
  void f32(float value) { put(std::bit_cast<std::uint32_t>(value)); }
  void f64(double value) { put(std::bit_cast<std::uint64_t>(value)); }
  void bytes(std::span<const std::uint8_t> data) { bytes_.insert(bytes_.end(), data.begin(), data.end()); }
  void zeros(std::size_t count) { bytes_.insert(bytes_.end(), count, 0); }
  // Overwrites 4 bytes already written (a size or checksum known only later).
  void patch_u32(std::size_t offset, std::uint32_t value) {
    for (int i = 0; i < 4; ++i) bytes_[offset + i] = static_cast<std::uint8_t>(value >> (8 * i));
  }

  std::size_t size() const { return bytes_.size(); }
  std::vector<std::uint8_t>& buffer() { return bytes_; }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  template <class U>
  void put(U value) {
    for (std::size_t i = 0; i < sizeof(U); ++i) bytes_.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
  }

  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
 public:
  // `base` is the offset of data[0] in the whole file, so errors name file offsets.
  explicit ByteReader(std::span<const std::uint8_t> data, std::size_t base = 0) : data_(data), base_(base) {}

  std::uint8_t u8() { return get<std::uint8_t>(); }
  std::uint16_t u16() { return get<std::uint16_t>(); }
  std::uint32_t u32() { return get<std::uint32_t>(); }
  std::uint64_t u64() { return get<std::uint64_t>(); }
  float f32() { return std::bit_cast<float>(get<std::uint32_t>()); }
  double f64() { return std::bit_cast<double>(get<std::uint64_t>()); }
  // The next `count` bytes, or an empty span (and the truncation error) when they are not there.
  std::span<const std::uint8_t> bytes(std::size_t count) {
    if (!take(count)) return {};
    return data_.subspan(offset_ - count, count);
  }

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  std::size_t offset() const { return offset_; }
  std::size_t remaining() const { return data_.size() - offset_; }

 private:
  bool take(std::size_t count) {
    if (!ok()) return false;
    if (count > remaining()) {
      error_ = "truncated at byte " + std::to_string(base_ + data_.size()) + " (needs " +
               std::to_string(count) + " bytes at byte " + std::to_string(base_ + offset_) + ")";
      return false;
    }
    offset_ += count;
    return true;
  }

  template <class U>
  U get() {
    if (!take(sizeof(U))) return 0;
    U value = 0;
    for (std::size_t i = 0; i < sizeof(U); ++i)
      value = static_cast<U>(value | static_cast<U>(static_cast<U>(data_[offset_ - sizeof(U) + i]) << (8 * i)));
    return value;
  }

  std::span<const std::uint8_t> data_;
  std::size_t base_ = 0;
  std::size_t offset_ = 0;
  std::string error_;
};

}  // namespace fvss::formats
