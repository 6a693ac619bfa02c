// campelo's public tier: the error kinds every entry point throws and the warning sink.
//  - InputError: the caller's file, flag, style or data is wrong; the message names it.
//  - EnvironmentError: anything else the caller can act on (a full disk, a missing tool).
//  - Warnings: the result is usable but doubtful; they go through Warn() to one sink.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace campelo {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EnvironmentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A warning: the computation goes on. The default sink prints "campelo: warning: …" to stderr;
// SetWarningSink replaces it (tests collect warnings, bindings forward them).
void Warn(const std::string& message);
using WarningSink = std::function<void(const std::string&)>;
WarningSink SetWarningSink(WarningSink sink);  // returns the previous sink

}  // namespace campelo
