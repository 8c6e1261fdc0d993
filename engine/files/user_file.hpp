// The door every user file comes in through: a regular file of at most limits::kMaxFileBytes,
// holding UTF-8 text without NUL bytes. The parsers (parse_yaml, parse_movement) check the text
// themselves, so text that never was a file (a test, a network request) passes the same door.
#pragma once

#include <string>
#include <string_view>

#include "engine/files/result.hpp"

namespace activa {

// The file's bytes. Refused with one diagnostic (no position, code "file.*"): cannot be opened
// (`cannot_open` is the message), not a regular file (a device, a FIFO, a folder), too large.
// Never reads more than the limit, whatever the file claims.
Result<std::string> read_user_file(const std::string& path, std::string_view cannot_open = "cannot open file");

// Reads `path` through the door, then parses its text: parse(text, path) -> Result<T>.
template <class Parse>
auto load_user_file(const std::string& path, Parse&& parse, std::string_view cannot_open = "cannot open file") {
  using R = decltype(parse(std::string(), path));
  auto text = read_user_file(path, cannot_open);
  if (!text) return R::failure(std::move(text.diagnostics));
  return parse(*text.value, path);
}

// Size, NUL bytes and UTF-8 of a text named `file`: empty if fine, else one located error.
Diagnostics check_user_text(std::string_view text, const std::string& file);

// 1-based line and byte column of `offset` in `text`.
SourceMark position_of(std::string_view text, std::size_t offset, const std::string& file);

}  // namespace activa
