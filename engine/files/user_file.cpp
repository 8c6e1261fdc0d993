#include "engine/files/user_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "engine/files/limits.hpp"
#include "engine/files/utf8.hpp"

namespace activa {
namespace {

std::string size_text(std::size_t bytes) {
  if (bytes % (1024 * 1024) == 0) return std::to_string(bytes / (1024 * 1024)) + " MiB";
  if (bytes % 1024 == 0) return std::to_string(bytes / 1024) + " KiB";
  return std::to_string(bytes) + " bytes";
}

std::string too_large(std::size_t bytes) {
  return "file is too large (" + std::to_string(bytes) + " bytes; the limit is " + size_text(limits::kMaxFileBytes) + ")";
}

// Closes the descriptor on every path out.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

SourceMark position_of(std::string_view text, std::size_t offset, const std::string& file) {
  SourceMark m{file, 1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++m.line;
      m.col = 1;
    } else {
      ++m.col;
    }
  }
  return m;
}

Diagnostics check_user_text(std::string_view text, const std::string& file) {
  if (text.size() > limits::kMaxFileBytes) return {error_at({file, 0, 0}, too_large(text.size()), "file.size")};
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos)
    return {error_at(position_of(text, nul, file), "NUL byte: a file must be text", "file.nul")};
  if (const std::size_t bad = first_invalid_utf8(text); bad != std::string_view::npos) {
    static const char* hex = "0123456789abcdef";
    const auto c = static_cast<unsigned char>(text[bad]);
    const std::string byte = {'0', 'x', hex[c >> 4], hex[c & 15]};
    return {error_at(position_of(text, bad, file), "invalid UTF-8 (byte " + byte + "): a file must be UTF-8 text",
                     "file.utf8")};
  }
  // YAML's printable characters: no C0 control but tab and line ends, no DEL, no C1 but NEL.
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const bool c1 = c == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) < 0xa0 &&
                    static_cast<unsigned char>(text[i + 1]) != 0x85;
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f || c1) {
      static const char* hex = "0123456789ABCDEF";
      const unsigned v = c1 ? static_cast<unsigned char>(text[i + 1]) : c;
      const std::string code = {'U', '+', '0', '0', hex[v >> 4], hex[v & 15]};
      return {error_at(position_of(text, i, file), "control character " + code + ": a file must be printable text",
                       "file.control")};
    }
  }
  return {};
}

Result<std::string> read_user_file(const std::string& path, std::string_view cannot_open) {
  const SourceMark where{path, 0, 0};
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused just below.
  const Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (f.fd < 0) return Result<std::string>::failure(error_at(where, std::string(cannot_open), "file.open"));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) return Result<std::string>::failure(error_at(where, std::string(cannot_open), "file.open"));
  if (S_ISDIR(st.st_mode)) return Result<std::string>::failure(error_at(where, "is a folder, not a file", "file.kind"));
  if (!S_ISREG(st.st_mode))
    return Result<std::string>::failure(
        error_at(where, "not a regular file (a device, a pipe or a socket cannot be read as a file)", "file.kind"));
  if (static_cast<std::size_t>(st.st_size) > limits::kMaxFileBytes)
    return Result<std::string>::failure(error_at(where, too_large(static_cast<std::size_t>(st.st_size)), "file.size"));
  // Read at most one byte past the limit: a file that grows while it is read is still bounded.
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char chunk[64 * 1024];
  while (text.size() <= limits::kMaxFileBytes) {
    const std::size_t want = std::min(sizeof chunk, limits::kMaxFileBytes + 1 - text.size());
    const ssize_t n = ::read(f.fd, chunk, want);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      return Result<std::string>::failure(
          error_at(where, std::string(cannot_open) + ": " + std::strerror(errno), "file.read"));
    }
    text.append(chunk, static_cast<std::size_t>(n));
  }
  if (text.size() > limits::kMaxFileBytes) return Result<std::string>::failure(error_at(where, too_large(text.size()), "file.size"));
  return Result<std::string>{std::move(text), {}};
}

}  // namespace activa
