// Shortest decimal text that reads back to exactly the same double (std::to_chars).
#pragma once

#include <string>

namespace mdn {

std::string format_number(double v);

}  // namespace mdn
