// The Manager's web pages at the root URL: the built files without the token (they are the
// repository's own), under a policy that lets a page load nothing from elsewhere; never a file
// outside their folder; the API still needs the token. Without built pages the root says how
// to build them.
#include <filesystem>

#include "tests/manager/fixture.hpp"
// After the fixture: httplib brings <resolv.h>, whose `_res` macro breaks Eigen's headers.
#include <httplib.h>

namespace activa::test {
namespace {

TEST(ManagerWeb, ServesThePagesWithoutTheTokenAndTheApiWithIt) {
  TempDir web("-site");  // not the fixture's own folder, which it empties
  std::filesystem::create_directories(web.file("site/chunks"));
  web.write("site/index.html", "<!doctype html><title>activa Manager</title>");
  web.write("site/app.js", "export const x = 1;");
  web.write("site/chunks/editor.js", "export const y = 2;");
  web.write("secret.txt", "not for the web");
  ManagedSimOptions o;
  o.server.web_root = web.file("site");
  ManagedSim m(o);
  m.cycle();
  httplib::Client c("127.0.0.1", m.session->port());

  const auto index = c.Get("/");
  ASSERT_TRUE(index);
  EXPECT_EQ(index->status, 200);
  EXPECT_NE(index->body.find("activa Manager"), std::string::npos);
  EXPECT_NE(index->get_header_value("Content-Type").find("text/html"), std::string::npos);
  EXPECT_NE(index->get_header_value("Content-Security-Policy").find("default-src 'self'"), std::string::npos);
  const auto js = c.Get("/chunks/editor.js");
  ASSERT_TRUE(js);
  EXPECT_EQ(js->status, 200);
  EXPECT_NE(js->get_header_value("Content-Type").find("javascript"), std::string::npos);

  for (const char* path : {"/../secret.txt", "/chunks/../../secret.txt", "/%2e%2e/secret.txt"}) {
    const auto r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_NE(r->status, 200) << path;
    EXPECT_EQ(r->body.find("not for the web"), std::string::npos) << path;
  }
  EXPECT_EQ(c.Get("/api/v1/components")->status, 401) << "the API still needs the token";
  EXPECT_EQ(c.Post("/index.html", "", "text/plain")->status, 401) << "only reading is public";
}

TEST(ManagerWeb, WithoutBuiltPagesTheRootSaysHowToBuildThem) {
  ManagedSimOptions o;
  o.server.web_root = "";  // none
  ManagedSim m(o);
  m.cycle();
  httplib::Client c("127.0.0.1", m.session->port());
  const auto r = c.Get("/");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_NE(r->body.find("npm ci"), std::string::npos) << r->body;
}

}  // namespace
}  // namespace activa::test
