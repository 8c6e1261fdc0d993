// What the fuzz targets share: the input as text, and a deterministic stream of numbers drawn
// from it (for the values a target feeds the code under test besides the file itself).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace activa::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// splitmix64 seeded by the input's bytes: the same input always draws the same values.
class Draws {
 public:
  Draws(const std::uint8_t* data, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) state_ = (state_ ^ data[i]) * 0x100000001b3ull;
  }
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Mostly ordinary values, sometimes the edges a guard should survive.
  double number() {
    switch (next() % 8) {
      case 0:
        return 0.0;
      case 1:
        return static_cast<double>(next() % 2000) - 1000.0;
      default:
        return (static_cast<double>(next() % 20001) - 10000.0) / 100.0;
    }
  }

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ull;
};

}  // namespace activa::fuzz
