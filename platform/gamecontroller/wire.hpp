// Little-endian cursors and the framing check shared by the SPL's wire messages (the
// GameController's two and the team message): every multi-byte field is little-endian with no
// padding, so fields are read and written one by one, whatever the host's layout and byte order.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

#include "platform/gamecontroller/messages.hpp"

namespace activa::gamecontroller::wire {

// Cursors over a buffer whose size the caller has checked.
struct Reader {
  const std::uint8_t* p;
  std::uint8_t u8() { return *p++; }
  std::uint16_t u16() {
    const auto v = static_cast<std::uint16_t>(p[0] | (p[1] << 8));
    p += 2;
    return v;
  }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  float f32() {
    const std::uint32_t v = static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
                            (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
    p += 4;
    return std::bit_cast<float>(v);
  }
};

struct Writer {
  std::uint8_t* p;
  void u8(std::uint8_t v) { *p++ = v; }
  void u16(std::uint16_t v) {
    *p++ = static_cast<std::uint8_t>(v & 0xff);
    *p++ = static_cast<std::uint8_t>(v >> 8);
  }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void f32(float f) {
    const auto v = std::bit_cast<std::uint32_t>(f);
    for (int i = 0; i < 4; ++i) *p++ = static_cast<std::uint8_t>(v >> (8 * i));
  }
  void bytes(const char* s, std::size_t n) {
    std::memcpy(p, s, n);
    p += n;
  }
};

// Size, header and version: the checks every reader of either message makes first.
inline bool framing(std::span<const std::uint8_t> b, std::size_t size, const char (&header)[4], std::uint8_t version,
             Rejection* why) {
  Rejection r = Rejection::None;
  if (b.size() != size)
    r = Rejection::WrongSize;
  else if (std::memcmp(b.data(), header, 4) != 0)
    r = Rejection::WrongHeader;
  else if (b[4] != version)
    r = Rejection::WrongVersion;
  if (why) *why = r;
  return r == Rejection::None;
}

}  // namespace activa::gamecontroller::wire
