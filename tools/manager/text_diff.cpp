#include "tools/manager/text_diff.hpp"

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <vector>

namespace activa::manager {
namespace {
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
}  // namespace

std::string line_diff(const std::string& before, const std::string& after) {
  const auto a = lines(before), b = lines(after);
  const std::size_t n = a.size(), m = b.size();
  std::string out;
  if ((n + 1) * (m + 1) > kMaxDiffCells) {
    for (const auto& l : a) out += "-" + l + "\n";
    for (const auto& l : b) out += "+" + l + "\n";
    return out;
  }
  // lcs[i][j]: length of the longest common subsequence of a[i..] and b[j..].
  std::vector<std::uint32_t> lcs((n + 1) * (m + 1), 0);
  auto at = [m1 = m + 1, &lcs](std::size_t i, std::size_t j) -> std::uint32_t& { return lcs[i * m1 + j]; };
  for (std::size_t i = n; i-- > 0;)
    for (std::size_t j = m; j-- > 0;)
      at(i, j) = a[i] == b[j] ? at(i + 1, j + 1) + 1 : std::max(at(i + 1, j), at(i, j + 1));
  std::size_t i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && a[i] == b[j]) {
      out += " " + a[i++] + "\n";
      ++j;
    } else if (i < n && (j == m || at(i + 1, j) >= at(i, j + 1))) {
      out += "-" + a[i++] + "\n";
    } else {
      out += "+" + b[j++] + "\n";
    }
  }
  return out;
}

}  // namespace activa::manager
