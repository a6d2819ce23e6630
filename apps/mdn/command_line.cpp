#include "command_line.hpp"

namespace mdn::cli {

namespace {
std::string& storage() {
  static std::string s;
  return s;
}
}  // namespace

void remember_command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (i == 0) a = "mdn";
    const bool plain = !a.empty() && a.find_first_of(" \t'\"$\\*?") == std::string::npos;
    s += (i ? " " : "") + (plain ? a : "'" + a + "'");
  }
  storage() = s;
}

const std::string& command_line() { return storage(); }

}  // namespace mdn::cli
