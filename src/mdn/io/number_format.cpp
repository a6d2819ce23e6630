#include "mdn/io/number_format.hpp"

#include <charconv>

namespace mdn {

std::string format_number(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace mdn
