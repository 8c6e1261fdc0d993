#include "platform/movement_file.hpp"

#include <charconv>
#include <set>
#include <sstream>

#include "engine/files/user_file.hpp"
#include "engine/files/yaml_reader.hpp"
#include "platform/angles.hpp"

namespace activa::platform {
namespace {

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

// Numbers as the YAML layer reads them; on failure `hint` says why, for the message.
bool to_number(const std::string& s, double& v, std::string& hint) {
  const NumberProblem p = read_number(s, v);
  hint = number_hint(p);
  return p == NumberProblem::None;
}

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

Result<JointSequence> parse_movement(const std::string& text, const std::string& file, const JointLookup& lookup) {
  Result<JointSequence> out;
  out.diagnostics = check_user_text(text, file);
  if (!out.diagnostics.empty()) return out;
  auto error = [&](int line, int col, const std::string& msg) { out.diagnostics.push_back(error_at({file, line, col}, msg)); };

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
  if (!out.diagnostics.empty()) return out;  // unknown joints: the limits below would be meaningless

  seq.angles.resize(n);
  seq.times.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const Line& al = lines[2 + j];
    for (const Token& t : al.tokens) {
      double v = 0;
      std::string hint;
      if (!to_number(t.text, v, hint)) {
        error(al.number, t.col, "expected an angle in degrees, found '" + t.text + "'" + hint);
        continue;
      }
      const double rad = radians(v);
      const JointRange& r = ranges[j];
      // A small tolerance: files are written in rounded degrees.
      if (rad < r.min - 1e-6 || rad > r.max + 1e-6) {
        error(al.number, t.col,
              "angle " + t.text + " deg of " + seq.joints[j] + " is outside its range [" + fmt(degrees(r.min)) + ", " +
                  fmt(degrees(r.max)) + "] deg");
      }
      seq.angles[j].push_back(rad);
    }
    const Line& tl = lines[2 + n + j];
    double prev = 0.0;
    bool first = true;
    for (const Token& t : tl.tokens) {
      double v = 0;
      std::string hint;
      if (!to_number(t.text, v, hint)) {
        error(tl.number, t.col, "expected a time in seconds, found '" + t.text + "'" + hint);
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
    if (seq.angles[j].size() != seq.times[j].size() && out.diagnostics.empty()) {
      error(tl.number, 1,
            seq.joints[j] + " has " + std::to_string(seq.angles[j].size()) + " angles (line " +
                std::to_string(al.number) + ") but " + std::to_string(seq.times[j].size()) + " times");
    }
    if (al.tokens.empty() && out.diagnostics.empty()) error(al.number, 1, "no angles for " + seq.joints[j]);
  }
  if (out.diagnostics.empty()) out.value = std::move(seq);
  return out;
}

Result<JointSequence> parse_movement(const std::string& text, const std::string& file, const JointTable& joints) {
  return parse_movement(text, file, JointLookup([&](const std::string& j, JointRange& r) {
                          auto it = joints.find(j);
                          if (it == joints.end()) return false;
                          r = it->second;
                          return true;
                        }));
}

Result<JointSequence> parse_movement(const std::string& text, const std::string& file, const Robot& robot) {
  return parse_movement(text, file, JointLookup([&](const std::string& j, JointRange& r) {
                          if (!robot.has_joint(j)) return false;
                          r = robot.joint_range(j);
                          return true;
                        }));
}

Result<JointSequence> load_movement(const std::string& path, const JointTable& joints) {
  return load_user_file(path, [&](const std::string& text, const std::string& file) { return parse_movement(text, file, joints); });
}

Result<JointSequence> load_movement(const std::string& path, const Robot& robot) {
  return load_user_file(path, [&](const std::string& text, const std::string& file) { return parse_movement(text, file, robot); });
}

namespace {

// `v` with the fewest decimals whose value through `back` (the parser's conversion) is exactly
// `target`, the value held in memory, so that a written file says what a person would type (30,
// 0.5) and yet parses to the same movement: rounding to fixed decimals turned a time of 4e-8 s
// into 0, which the parser then refuses, and an angle at a joint's limit into one just outside it.
template <class Back>
std::string exact_text(double v, Back back, double target) {
  if (v == 0.0) v = 0.0;  // no "-0" in a file
  char buf[64];
  for (int decimals = 0; decimals <= 12; ++decimals) {
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    double again = 0;
    if (r.ec == std::errc() && std::from_chars(buf, r.ptr, again).ec == std::errc() && back(again) == target) {
      return {buf, r.ptr};
    }
  }
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest that reads back as v, e.g. 4e-14
  return {buf, r.ptr};
}

}  // namespace

std::string format_movement(const JointSequence& seq) {
  std::ostringstream o;
  o << seq.name << "\n";
  for (std::size_t j = 0; j < seq.joints.size(); ++j) o << (j ? " " : "") << seq.joints[j];
  o << "\n";
  for (const auto& a : seq.angles) {
    for (std::size_t k = 0; k < a.size(); ++k) o << (k ? " " : "") << exact_text(degrees(a[k]), radians, a[k]);
    o << "\n";
  }
  const auto same = [](double t) { return t; };
  for (const auto& t : seq.times) {
    for (std::size_t k = 0; k < t.size(); ++k) o << (k ? " " : "") << exact_text(t[k], same, t[k]);
    o << "\n";
  }
  return o.str();
}

}  // namespace activa::platform
