// Who may talk to the Manager: a random token per run (or one read from a file), compared in
// constant time, and the address it listens on ("ADDR:PORT", loopback unless told otherwise).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "engine/files/result.hpp"

namespace activa::manager {

// 32 hex digits from the system's random source.
std::string random_token();
// Same length and bytes, in a time that does not depend on where they differ.
bool tokens_equal(std::string_view given, std::string_view expected);
// The first line of `path` (read through the door of every user file), without surrounding
// blanks; refused if it cannot be read or is shorter than 16 characters.
Result<std::string> read_token_file(const std::string& path);

struct ListenAddress {
  std::string host = "127.0.0.1";
  int port = 7070;  // 0: any free port
  bool off = false;
  bool loopback() const;
};
// "ADDR:PORT", "PORT", "off". nullopt (and `error`) if it is none of these.
std::optional<ListenAddress> parse_listen_address(std::string_view text, std::string& error);

}  // namespace activa::manager
