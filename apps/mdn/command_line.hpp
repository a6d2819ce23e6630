// The exact command line of this process, for model sidecars.
#pragma once

#include <string>

namespace mdn::cli {

void remember_command_line(int argc, char** argv);
const std::string& command_line();

}  // namespace mdn::cli
