#include "engine/language/internal/file_watcher.hpp"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>

namespace activa {

bool is_editor_temporary(const std::string& n) {
  if (n.empty() || n[0] == '.' || n[0] == '#') return true;
  if (n.back() == '~') return true;
  if (n == "4913") return true;
  const auto ends = [&](const char* s) {
    const std::string e(s);
    return n.size() >= e.size() && n.compare(n.size() - e.size(), e.size(), e) == 0;
  };
  return ends(".swp") || ends(".swx") || ends(".tmp");
}

FileWatcher::FileWatcher(const std::vector<std::string>& dirs, std::string extension) : extension_(std::move(extension)) {
  fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ < 0) return;
  for (const auto& d : dirs) {
    const int wd = inotify_add_watch(fd_, d.c_str(), IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE | IN_MOVED_FROM);
    if (wd >= 0) watches_.emplace_back(wd, d);
  }
}

FileWatcher::~FileWatcher() {
  if (fd_ >= 0) close(fd_);
}

bool FileWatcher::read_events(std::set<std::string>& changed) {
  alignas(inotify_event) char buf[8192];
  bool any = false;
  for (;;) {
    const ssize_t n = read(fd_, buf, sizeof buf);
    if (n <= 0) break;
    for (ssize_t off = 0; off < n;) {
      const auto* ev = reinterpret_cast<const inotify_event*>(buf + off);
      off += static_cast<ssize_t>(sizeof(inotify_event) + ev->len);
      if (ev->len == 0) continue;
      const std::string name(ev->name);
      if (is_editor_temporary(name)) continue;
      if (name.size() < extension_.size() || name.compare(name.size() - extension_.size(), extension_.size(), extension_) != 0)
        continue;
      // A bare IN_CREATE is followed by the writes and IN_CLOSE_WRITE: wait for that one.
      if ((ev->mask & IN_CREATE) && !(ev->mask & IN_ISDIR)) continue;
      for (const auto& [wd, dir] : watches_)
        if (wd == ev->wd) changed.insert(dir + "/" + name);
      any = true;
    }
  }
  return any;
}

std::set<std::string> FileWatcher::wait(int timeout_ms, int debounce_ms) {
  std::set<std::string> changed;
  if (fd_ < 0) return changed;
  pollfd p{fd_, POLLIN, 0};
  int wait_ms = timeout_ms;
  for (;;) {
    const int r = poll(&p, 1, wait_ms);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    const bool relevant = read_events(changed);
    if (relevant || !changed.empty()) wait_ms = debounce_ms;  // keep collecting the burst
  }
  return changed;
}

}  // namespace activa
