#pragma once
// The one exception type of the project. Its message is complete and meant for the user:
// it names the file, the key or line, the offending value and what was expected.
#include <stdexcept>
#include <string>

namespace tt {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tt
