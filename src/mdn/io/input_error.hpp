// InputError: what every reader throws for bad user input (a file that is missing, truncated,
// malformed, too large, or of the wrong kind). The message is one line, "file:line: what was
// expected, what was found" (the line is left out when it does not apply). The mdn command prints
// it and exits with code 2; anything else that escapes is a failure (exit 1).
// Public header (include/mdn/mdn.hpp).
#pragma once

#include <stdexcept>
#include <string>

namespace mdn {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, long line, const std::string& what)
      : std::runtime_error(format(file, line, what)), file_(file), line_(line) {}
  InputError(const std::string& file, const std::string& what) : InputError(file, 0, what) {}
  const std::string& file() const { return file_; }
  long line() const { return line_; }

 private:
  static std::string format(const std::string& file, long line, const std::string& what) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    return s + ": " + what;
  }
  std::string file_;
  long line_;
};

}  // namespace mdn
