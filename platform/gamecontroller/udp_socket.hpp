// A non-blocking IPv4 UDP socket: what both ends of the GameController link need and nothing
// more. Receiving never blocks (a control loop polls it on its own schedule); only wait() does,
// and only the link's network thread calls it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace activa::gamecontroller {

struct Endpoint {
  std::uint32_t address = 0;  // host byte order; 0x7f000001 is 127.0.0.1
  std::uint16_t port = 0;
  bool operator==(const Endpoint&) const = default;
  std::string str() const;  // "127.0.0.1:3838"
};

// "a.b.c.d" (dotted IPv4 only: no name lookup, so nothing reaches the network by surprise).
std::optional<std::uint32_t> parse_ipv4(const std::string& text);

class UdpSocket {
 public:
  UdpSocket() = default;
  ~UdpSocket();
  UdpSocket(UdpSocket&& o) noexcept;
  UdpSocket& operator=(UdpSocket&& o) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // Binds to `at` (port 0: a free port the system picks) with broadcasts allowed both ways.
  // Returns an empty string, or what went wrong ("bind 0.0.0.0:3838: Address already in use").
  std::string open(const Endpoint& at);
  void close();
  bool is_open() const { return fd_ >= 0; }
  Endpoint local() const;  // the bound address and port

  bool send_to(std::span<const std::uint8_t> bytes, const Endpoint& to);
  // The next waiting datagram, or nothing; never blocks. `size` is the datagram's real size even
  // when it did not fit (then only buffer.size() bytes were kept), so oversize packets can be
  // told apart from ones of the right size.
  struct Datagram {
    std::size_t size = 0;
    Endpoint from;
  };
  std::optional<Datagram> receive(std::span<std::uint8_t> buffer);
  // Blocks until a datagram is waiting or `timeout_s` passed; true if one is waiting.
  bool wait(double timeout_s) const;

 private:
  int fd_ = -1;
};

}  // namespace activa::gamecontroller
