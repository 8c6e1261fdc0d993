#include "platform/movement_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <set>
#include <sstream>

namespace activa::platform {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Token {
  std::string text;
  int col = 0;  // 1-based
};

struct Line {
  int number = 0;  // 1-based
  std::vector<Token> tokens;
};

std::vector<Token> split(const std::string& s) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    if (i >= s.size()) break;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t' && s[i] != '\r') ++i;
    out.push_back({s.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return out;
}

bool to_number(const std::string& s, double& v) {
  const char* b = s.c_str();
  char* e = nullptr;
  errno = 0;
  v = std::strtod(b, &e);
  return e != b && *e == '\0' && errno == 0 && std::isfinite(v);
}

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

MovementParse parse_movement(const std::string& text, const std::string& file, const JointLookup& lookup) {
  MovementParse out;
  auto error = [&](int line, int col, const std::string& msg) { out.errors.push_back(format_error(file, line, col, msg)); };

  std::vector<Line> lines;
  {
    std::istringstream in(text);
    std::string s;
    int n = 0;
    while (std::getline(in, s)) {
      ++n;
      Line l{n, split(s)};
      if (l.tokens.empty() || l.tokens.front().text[0] == '#') continue;
      lines.push_back(std::move(l));
    }
  }
  if (lines.empty()) {
    error(1, 1, "empty movement file: expected a name line, a joint-names line, then angle and time lines");
    return out;
  }
  JointSequence seq;
  const Line& name = lines[0];
  seq.name = name.tokens[0].text;
  for (std::size_t i = 1; i < name.tokens.size(); ++i) seq.name += " " + name.tokens[i].text;
  if (lines.size() < 2) {
    error(name.number + 1, 1, "missing the line of joint names after the movement name");
    return out;
  }
  const Line& jl = lines[1];
  std::vector<JointRange> ranges;
  std::set<std::string> seen;
  for (const Token& t : jl.tokens) {
    JointRange r;
    if (!lookup(t.text, r)) {
      error(jl.number, t.col, "unknown joint '" + t.text + "'");
    } else if (!seen.insert(t.text).second) {
      error(jl.number, t.col, "joint '" + t.text + "' listed twice");
    }
    seq.joints.push_back(t.text);
    ranges.push_back(r);
  }
  const std::size_t n = seq.joints.size();
  const std::size_t body = lines.size() - 2;
  if (body != 2 * n) {
    if (body < 2 * n) {
      error(jl.number, 1,
            std::to_string(n) + " joints need " + std::to_string(2 * n) + " lines (angles then times), found " +
                std::to_string(body));
    } else {
      error(lines[2 + 2 * n].number, 1,
            "extra line: " + std::to_string(n) + " joints need exactly " + std::to_string(2 * n) +
                " lines (angles then times)");
    }
    return out;
  }
  if (!out.errors.empty()) return out;  // unknown joints: the limits below would be meaningless

  seq.angles.resize(n);
  seq.times.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const Line& al = lines[2 + j];
    for (const Token& t : al.tokens) {
      double v = 0;
      if (!to_number(t.text, v)) {
        error(al.number, t.col, "expected an angle in degrees, found '" + t.text + "'");
        continue;
      }
      const double rad = v * kDeg;
      const JointRange& r = ranges[j];
      // A small tolerance: files are written in rounded degrees.
      if (rad < r.min - 1e-6 || rad > r.max + 1e-6) {
        error(al.number, t.col,
              "angle " + t.text + " deg of " + seq.joints[j] + " is outside its range [" + fmt(r.min / kDeg) + ", " +
                  fmt(r.max / kDeg) + "] deg");
      }
      seq.angles[j].push_back(rad);
    }
    const Line& tl = lines[2 + n + j];
    double prev = 0.0;
    bool first = true;
    for (const Token& t : tl.tokens) {
      double v = 0;
      if (!to_number(t.text, v)) {
        error(tl.number, t.col, "expected a time in seconds, found '" + t.text + "'");
        continue;
      }
      if (first && v <= 0.0) {
        error(tl.number, t.col, "the first time of " + seq.joints[j] + " must be after the start (> 0), found " + t.text);
      } else if (!first && v <= prev) {
        error(tl.number, t.col, "times of " + seq.joints[j] + " must increase: " + t.text + " is not after " + fmt(prev));
      }
      first = false;
      prev = v;
      seq.times[j].push_back(v);
    }
    if (seq.angles[j].size() != seq.times[j].size() && out.errors.empty()) {
      error(tl.number, 1,
            seq.joints[j] + " has " + std::to_string(seq.angles[j].size()) + " angles (line " +
                std::to_string(al.number) + ") but " + std::to_string(seq.times[j].size()) + " times");
    }
    if (al.tokens.empty() && out.errors.empty()) error(al.number, 1, "no angles for " + seq.joints[j]);
  }
  if (out.errors.empty()) out.sequence = std::move(seq);
  return out;
}

MovementParse parse_movement(const std::string& text, const std::string& file, const JointTable& joints) {
  return parse_movement(text, file, JointLookup([&](const std::string& j, JointRange& r) {
                          auto it = joints.find(j);
                          if (it == joints.end()) return false;
                          r = it->second;
                          return true;
                        }));
}

MovementParse parse_movement(const std::string& text, const std::string& file, const Robot& robot) {
  return parse_movement(text, file, JointLookup([&](const std::string& j, JointRange& r) {
                          if (!robot.has_joint(j)) return false;
                          r = robot.joint_range(j);
                          return true;
                        }));
}

namespace {
bool read_file(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  text = ss.str();
  return true;
}
}  // namespace

MovementParse load_movement(const std::string& path, const JointTable& joints) {
  std::string text;
  if (!read_file(path, text)) return MovementParse{std::nullopt, {format_error(path, 1, 1, "cannot open file")}};
  return parse_movement(text, path, joints);
}

MovementParse load_movement(const std::string& path, const Robot& robot) {
  std::string text;
  if (!read_file(path, text)) return MovementParse{std::nullopt, {format_error(path, 1, 1, "cannot open file")}};
  return parse_movement(text, path, robot);
}

std::string format_movement(const JointSequence& seq) {
  std::ostringstream o;
  o << seq.name << "\n";
  for (std::size_t j = 0; j < seq.joints.size(); ++j) o << (j ? " " : "") << seq.joints[j];
  o << "\n" << std::fixed;
  for (const auto& a : seq.angles) {
    for (std::size_t k = 0; k < a.size(); ++k) o << (k ? " " : "") << std::setprecision(1) << a[k] / kDeg;
    o << "\n";
  }
  for (const auto& t : seq.times) {
    for (std::size_t k = 0; k < t.size(); ++k) o << (k ? " " : "") << std::setprecision(3) << t[k];
    o << "\n";
  }
  return o.str();
}

}  // namespace activa::platform
