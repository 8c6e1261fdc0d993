// The door every user file comes in through: regular files only, at most the size limit (never
// reading more), UTF-8 text without NUL bytes or control characters, each refusal one diagnostic.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "engine/files/limits.hpp"
#include "engine/files/user_file.hpp"
#include "tests/support/temp_dir.hpp"

namespace activa::test {
namespace {

std::string only(const Diagnostics& d) {
  EXPECT_EQ(d.size(), 1u) << to_text(d);
  return d.empty() ? "" : d[0].str();
}

TEST(Door, ReadsARegularFile) {
  TempDir dir;
  const auto r = read_user_file(dir.write("a.yaml", "x: 1\n"));
  ASSERT_TRUE(r) << r.message();
  EXPECT_EQ(*r, "x: 1\n");
}

TEST(Door, AMissingFileSaysSoWithTheCallersWords) {
  EXPECT_EQ(only(read_user_file("/nonexistent/a.yaml").diagnostics), "/nonexistent/a.yaml: error: cannot open file");
  EXPECT_EQ(only(read_user_file("/nonexistent/a.yaml", "cannot open scenario file").diagnostics),
            "/nonexistent/a.yaml: error: cannot open scenario file");
}

// `robot_config: /dev/zero` used to be read until bad_alloc.
TEST(Door, ADeviceIsRefusedWithoutReadingIt) {
  const auto r = read_user_file("/dev/zero");
  EXPECT_FALSE(r);
  EXPECT_EQ(only(r.diagnostics),
            "/dev/zero: error: not a regular file (a device, a pipe or a socket cannot be read as a file)");
  EXPECT_EQ(r.diagnostics[0].code, "file.kind");
}

// Opening a FIFO for reading would wait for a writer forever.
TEST(Door, AFifoIsRefusedWithoutWaiting) {
  TempDir dir;
  const std::string fifo = dir.file("pipe.yaml");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(only(read_user_file(fifo).diagnostics),
            fifo + ": error: not a regular file (a device, a pipe or a socket cannot be read as a file)");
}

TEST(Door, AFolderIsRefused) {
  TempDir dir;
  EXPECT_EQ(only(read_user_file(dir.path()).diagnostics), dir.path() + ": error: is a folder, not a file");
}

TEST(Door, TheSizeLimitHolds) {
  TempDir dir;
  const std::string at = dir.write("at.yaml", std::string(limits::kMaxFileBytes, '#'));
  EXPECT_TRUE(read_user_file(at));
  const std::string over = dir.write("over.yaml", std::string(limits::kMaxFileBytes + 1, '#'));
  const auto r = read_user_file(over);
  EXPECT_EQ(only(r.diagnostics), over + ": error: file is too large (1048577 bytes; the limit is 1 MiB)");
  EXPECT_EQ(r.diagnostics[0].code, "file.size");
  EXPECT_EQ(only(check_user_text(std::string(limits::kMaxFileBytes + 1, '#'), "t.yaml")),
            "t.yaml: error: file is too large (1048577 bytes; the limit is 1 MiB)");
}

TEST(Door, NulBytesAreRefusedWithTheirPosition) {
  EXPECT_EQ(only(check_user_text(std::string("a: 1\nb: x\0y\n", 12), "t.yaml")),
            "t.yaml:2:5: error: NUL byte: a file must be text");
}

TEST(Door, InvalidUtf8IsRefusedWithItsPosition) {
  EXPECT_EQ(only(check_user_text("name: caf\xe9\n", "t.yaml")),
            "t.yaml:1:10: error: invalid UTF-8 (byte 0xe9): a file must be UTF-8 text");
  // Runs of continuation bytes made valijson read out of bounds.
  EXPECT_EQ(only(check_user_text("a: \x80\x80\x80\x80\x80\x80\x80\x80\x80\x80\x80\x80\x80\x80\x80\x80\n", "t.yaml")),
            "t.yaml:1:4: error: invalid UTF-8 (byte 0x80): a file must be UTF-8 text");
  for (const char* bad : {"\xc0\xaf",          // overlong '/'
                          "\xed\xa0\x80",      // a surrogate
                          "\xf4\x90\x80\x80",  // above U+10FFFF
                          "\xe2\x82",          // cut short
                          "\xff"})
    EXPECT_FALSE(check_user_text(std::string("x: ") + bad, "t.yaml").empty()) << bad;
}

TEST(Door, ValidUtf8TabsAndLineEndsPass) {
  EXPECT_TRUE(check_user_text("name: Caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\r\n\tdoc: x\n", "t.yaml").empty());
  EXPECT_TRUE(check_user_text("\xef\xbb\xbfx: 1\n", "t.yaml").empty());  // a byte order mark
}

TEST(Door, ControlCharactersAreRefused) {
  EXPECT_EQ(only(check_user_text("a: 1\nname: \x1b[2Kx\n", "t.yaml")),
            "t.yaml:2:7: error: control character U+001B: a file must be printable text");
  EXPECT_EQ(only(check_user_text("a: \xc2\x9b", "t.yaml")),
            "t.yaml:1:4: error: control character U+009B: a file must be printable text");
  EXPECT_FALSE(check_user_text("a: \x7f", "t.yaml").empty());
}

TEST(Door, PositionsAreOneBasedLinesAndByteColumns) {
  const SourceMark m = position_of("ab\ncd\nef", 7, "f");
  EXPECT_EQ(m.line, 3);
  EXPECT_EQ(m.col, 2);
}

}  // namespace
}  // namespace activa::test
