#include "tools/manager/access.hpp"

#include <charconv>
#include <random>

#include "engine/files/user_file.hpp"

namespace activa::manager {

std::string random_token() {
  std::random_device rd;  // getrandom(2) on Linux
  static const char* hex = "0123456789abcdef";
  std::string t;
  for (int i = 0; i < 4; ++i) {
    std::uint32_t v = rd();
    for (int k = 0; k < 8; ++k, v >>= 4) t += hex[v & 15];
  }
  return t;
}

bool tokens_equal(std::string_view given, std::string_view expected) {
  // Every byte of the expected token is looked at, whatever the given one is.
  unsigned diff = given.size() == expected.size() ? 0u : 1u;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const unsigned char g = i < given.size() ? static_cast<unsigned char>(given[i]) : 0;
    diff |= g ^ static_cast<unsigned char>(expected[i]);
  }
  return diff == 0 && !expected.empty();
}

Result<std::string> read_token_file(const std::string& path) {
  auto text = read_user_file(path, "cannot read the manager token");
  if (!text) return text;
  std::string line = text.value->substr(0, text.value->find('\n'));
  const auto b = line.find_first_not_of(" \t\r");
  const auto e = line.find_last_not_of(" \t\r");
  line = b == std::string::npos ? std::string() : line.substr(b, e - b + 1);
  if (line.size() < 16)
    return Result<std::string>::failure(
        error_at({path, 1, static_cast<int>(b == std::string::npos ? 1 : b + 1)}, "the manager token must be at least 16 characters"));
  return Result<std::string>{std::move(line), {}};
}

bool ListenAddress::loopback() const { return host == "127.0.0.1" || host == "localhost" || host == "::1"; }

std::optional<ListenAddress> parse_listen_address(std::string_view text, std::string& error) {
  ListenAddress a;
  if (text == "off") {
    a.off = true;
    return a;
  }
  std::string_view port = text;
  if (const auto colon = text.rfind(':'); colon != std::string_view::npos) {
    a.host = std::string(text.substr(0, colon));
    port = text.substr(colon + 1);
    if (a.host.size() > 2 && a.host.front() == '[' && a.host.back() == ']') a.host = a.host.substr(1, a.host.size() - 2);
  }
  int p = -1;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), p);
  if (a.host.empty() || port.empty() || ec != std::errc() || end != port.data() + port.size() || p < 0 || p > 65535) {
    error = "--manager: expected ADDR:PORT (port 0: any free one), PORT or off, got '" + std::string(text) + "'";
    return std::nullopt;
  }
  a.port = p;
  return a;
}

}  // namespace activa::manager
