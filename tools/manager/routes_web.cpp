// The Manager's web pages (tools/manager/web, bundled into the build folder's web/): static
// files at the root URL, without the token (they are the repository's own; every API call they
// make needs it). Served only from this folder and only under a policy that lets a page load
// nothing from elsewhere: at a competition there is no internet, and a page must not call out.
#include <filesystem>

#include "tools/manager/server_internal.hpp"

namespace activa::manager {

using httplib::Request;
using httplib::Response;

void ManagerServer::Impl::web_routes() {
  std::error_code ec;
  const std::string dir = options.web_root ? *options.web_root : ServerOptions::default_web_root();
  if (!dir.empty() && std::filesystem::is_regular_file(std::filesystem::path(dir) / "index.html", ec)) {
    http.set_mount_point("/", dir,
                         {{"Content-Security-Policy",
                           "default-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; "
                           "connect-src 'self'; frame-ancestors 'none'"},
                          {"X-Content-Type-Options", "nosniff"},
                          {"Cache-Control", "no-cache"}});
    return;
  }
  http.Get("/", [dir](const Request&, Response& res) {
    res.set_content("activa manager: the API is under /api/v1 (docs/manager-api.md). The web pages are not built"
                    " (looked in " + (dir.empty() ? std::string("no folder") : dir) +
                    "): run `npm ci` in tools/manager/web (tools/install-deps.sh does it), then build again.\n",
                    "text/plain");
  });
}

}  // namespace activa::manager
