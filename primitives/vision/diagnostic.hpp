// A problem found in an input file, as a value the user can act on:
// "file:line:col: error: message" (line and column 1-based; 0 when unknown).
#pragma once

#include <string>
#include <vector>

namespace activa::perception {

struct Diagnostic {
  std::string file;
  int line = 0;
  int col = 0;
  std::string message;

  std::string str() const {
    // Appends one piece at a time: GCC 12 warns falsely (-Wrestrict) on "lit" + std::string.
    std::string s = file;
    if (line > 0) {
      s.append(":").append(std::to_string(line));
      if (col > 0) s.append(":").append(std::to_string(col));
    }
    s.append(": error: ").append(message);
    return s;
  }
};

using Diagnostics = std::vector<Diagnostic>;

}  // namespace activa::perception
