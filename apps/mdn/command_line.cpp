#include "commands.hpp"

namespace mdn::cli {

std::string quoted_command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (i == 0) a = "mdn";
    const bool plain = !a.empty() && a.find_first_of(" \t'\"$\\*?") == std::string::npos;
    s += (i ? " " : "") + (plain ? a : "'" + a + "'");
  }
  return s;
}

}  // namespace mdn::cli
