// Error kinds kept apart, in the manner of pbrt-v4:
//  - InputError: the user's file, flag or style is wrong. The CLI prints the message and exits 2.
//  - programmer errors use assert() / std::logic_error and are bugs, not messages.
#pragma once

#include <stdexcept>
#include <string>

namespace campelo {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Prefixes a message with the file it concerns: "FILE: problem".
inline InputError FileError(const std::string& path, const std::string& problem) {
  return InputError(path + ": " + problem);
}

}  // namespace campelo
