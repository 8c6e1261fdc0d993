#include "platform/gamecontroller/udp_socket.hpp"

#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace activa::gamecontroller {
namespace {

sockaddr_in to_sockaddr(const Endpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(e.port);
  a.sin_addr.s_addr = htonl(e.address);
  return a;
}

}  // namespace

std::string Endpoint::str() const {
  return std::to_string(address >> 24) + "." + std::to_string((address >> 16) & 0xff) + "." +
         std::to_string((address >> 8) & 0xff) + "." + std::to_string(address & 0xff) + ":" + std::to_string(port);
}

std::optional<std::uint32_t> parse_ipv4(const std::string& text) {
  in_addr a{};
  if (inet_pton(AF_INET, text.c_str(), &a) != 1) return std::nullopt;
  return ntohl(a.s_addr);
}

UdpSocket::~UdpSocket() { close(); }

UdpSocket::UdpSocket(UdpSocket&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }

UdpSocket& UdpSocket::operator=(UdpSocket&& o) noexcept {
  if (this != &o) {
    close();
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

void UdpSocket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::string UdpSocket::open(const Endpoint& at) {
  close();
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return std::string("socket: ") + std::strerror(errno);
  const int one = 1;
  // Broadcast: the GameController sends to the subnet's broadcast address, and a robot may be
  // asked to. Reuse: a restarted program can bind its port again at once.
  ::setsockopt(fd, SOL_SOCKET, SO_BROADCAST, &one, sizeof one);
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  const sockaddr_in a = to_sockaddr(at);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const std::string err = "bind " + at.str() + ": " + std::strerror(errno);
    ::close(fd);
    return err;
  }
  fd_ = fd;
  return {};
}

Endpoint UdpSocket::local() const {
  sockaddr_in a{};
  socklen_t n = sizeof a;
  if (fd_ < 0 || ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &n) != 0) return {};
  return {ntohl(a.sin_addr.s_addr), ntohs(a.sin_port)};
}

bool UdpSocket::send_to(std::span<const std::uint8_t> bytes, const Endpoint& to) {
  if (fd_ < 0) return false;
  const sockaddr_in a = to_sockaddr(to);
  const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  return n == static_cast<ssize_t>(bytes.size());
}

std::optional<UdpSocket::Datagram> UdpSocket::receive(std::span<std::uint8_t> buffer) {
  if (fd_ < 0) return std::nullopt;
  sockaddr_in a{};
  socklen_t n = sizeof a;
  // MSG_TRUNC: the return value is the datagram's full length, so a 200-byte packet is not
  // mistaken for a 118-byte one that filled the buffer.
  const ssize_t got =
      ::recvfrom(fd_, buffer.data(), buffer.size(), MSG_TRUNC | MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&a), &n);
  if (got < 0) return std::nullopt;
  return Datagram{static_cast<std::size_t>(got), {ntohl(a.sin_addr.s_addr), ntohs(a.sin_port)}};
}

bool UdpSocket::wait(double timeout_s) const {
  if (fd_ < 0) return false;
  pollfd p{fd_, POLLIN, 0};
  const int ms = timeout_s <= 0 ? 0 : static_cast<int>(timeout_s * 1000);
  return ::poll(&p, 1, ms) > 0 && (p.revents & POLLIN);
}

}  // namespace activa::gamecontroller
