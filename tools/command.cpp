#include "tools/command.hpp"

namespace activa::tools {

std::vector<Command>& commands() {
  static std::vector<Command> c;
  return c;
}

int& exit_code() {
  static int code = 0;
  return code;
}

}  // namespace activa::tools
