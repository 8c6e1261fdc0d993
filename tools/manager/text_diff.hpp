// A line diff of two small texts, for showing what a save would change before it overwrites a
// file: each line of the result starts with ' ' (kept), '-' (only in `before`) or '+' (only in
// `after`). Longest common subsequence of lines; texts too large for that (more than
// kMaxDiffCells line pairs) come back as all of `before` removed and all of `after` added.
#pragma once

#include <cstddef>
#include <string>

namespace activa::manager {

// 4 MB of table at most per request, whatever a client sends; a movement file has ~20 lines.
inline constexpr std::size_t kMaxDiffCells = 1'000'000;

std::string line_diff(const std::string& before, const std::string& after);

}  // namespace activa::manager
