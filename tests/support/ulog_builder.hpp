// A PX4 ULog written byte by byte, for tests of the ULog reader and of what reads flight logs.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "arena/format/ulog.hpp"

namespace arena::test {

using Bytes = std::vector<unsigned char>;

/// A ULog written byte by byte: the header, then each message as asked.
class Builder {
 public:
  explicit Builder(std::uint64_t start = 1000) {
    bytes_ = {0x55, 0x4c, 0x6f, 0x67, 0x01, 0x12, 0x35, 0x01};
    put64(start);
  }
  Builder& message(char type, const Bytes& payload) {
    put16(static_cast<std::uint16_t>(payload.size()));
    bytes_.push_back(static_cast<unsigned char>(type));
    bytes_.insert(bytes_.end(), payload.begin(), payload.end());
    return *this;
  }
  Builder& flags(std::uint8_t compat, std::uint8_t incompat, std::array<std::uint64_t, 3> offsets = {}) {
    Bytes p(40, 0);
    p[0] = compat;
    p[8] = incompat;
    for (int i = 0; i < 3; ++i) std::memcpy(p.data() + 16 + 8 * i, &offsets[i], 8);
    return message('B', p);
  }
  Builder& format(const std::string& text) { return message('F', Bytes(text.begin(), text.end())); }
  Builder& info(const std::string& key, const Bytes& value, char type = 'I', int prefix = -1) {
    Bytes p;
    if (prefix >= 0) p.push_back(static_cast<unsigned char>(prefix));
    p.push_back(static_cast<unsigned char>(key.size()));
    p.insert(p.end(), key.begin(), key.end());
    p.insert(p.end(), value.begin(), value.end());
    return message(type, p);
  }
  Builder& subscribe(std::uint8_t multi, std::uint16_t id, const std::string& name) {
    Bytes p = {multi, static_cast<unsigned char>(id & 0xff), static_cast<unsigned char>(id >> 8)};
    p.insert(p.end(), name.begin(), name.end());
    return message('A', p);
  }
  Builder& data(std::uint16_t id, const Bytes& payload) {
    Bytes p = {static_cast<unsigned char>(id & 0xff), static_cast<unsigned char>(id >> 8)};
    p.insert(p.end(), payload.begin(), payload.end());
    return message('D', p);
  }
  std::size_t size() const { return bytes_.size(); }
  Bytes& bytes() { return bytes_; }

 private:
  void put16(std::uint16_t v) { bytes_.push_back(v & 0xff), bytes_.push_back(v >> 8); }
  void put64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<unsigned char>(v >> (8 * i)));
  }
  Bytes bytes_;
};
template <typename T>
inline Bytes le(T v) {
  Bytes b(sizeof v);
  std::memcpy(b.data(), &v, sizeof v);
  return b;
}
inline Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

/// Writes the bytes to `path`.
inline void writeBytes(const std::string& path, const Bytes& b) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

}  // namespace arena::test
