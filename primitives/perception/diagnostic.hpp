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
    std::string s = file;
    if (line > 0) {
      s += ":" + std::to_string(line);
      if (col > 0) s += ":" + std::to_string(col);
    }
    return s + ": error: " + message;
  }
};

using Diagnostics = std::vector<Diagnostic>;

}  // namespace activa::perception
