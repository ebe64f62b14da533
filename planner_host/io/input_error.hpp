// The one error type for bad input on the host side: it names where (file, line, element) and what
// was expected. The CLI prints it and exits with code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace cograsp::io {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "file:line: element: message" (line omitted when 0, element when empty).
inline InputError input_error(const std::string& file, int line, const std::string& element,
                              const std::string& message) {
  // Appended piece by piece: GCC 12 reports a false -Wrestrict for chained string operator+.
  std::string where = file;
  if (line > 0) where.append(":").append(std::to_string(line));
  if (!element.empty()) where.append(": ").append(element);
  where.append(": ").append(message);
  return InputError(where);
}

}  // namespace cograsp::io
