// Error kinds kept apart, in the manner of pbrt-v4:
//  - InputError: the user's file, flag or style is wrong. Exit 2, one line naming the file.
//  - EnvironmentError: anything else the user can act on (a full disk, a missing tool).
//    Exit 1.
//  - Warnings: the result is usable but doubtful; they go through Warn() to one sink.
//  - Programmer errors: CAMPELO_CHECK and std::logic_error. Bugs, not messages: exit 3.
// ExitCodeForCurrentException is the one place that maps the kinds to exit codes.
#pragma once

#include <campelo/error.h>

#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>

namespace campelo {

// Prefixes a message with the file it concerns: "FILE: problem".
inline InputError FileError(const std::string& path, const std::string& problem) {
  return InputError(path + ": " + problem);
}

// Call inside a catch block: prints "campelo: error: …" (or "internal error") to `err` and
// returns 2 for InputError, 1 for EnvironmentError, 3 for everything else. `rewrite`, when
// given, rewords the message of an InputError (app/ maps library field names to flags).
int ExitCodeForCurrentException(
    std::ostream& err, const std::function<std::string(const std::string&)>& rewrite = nullptr);

}  // namespace campelo

// A broken invariant inside the library (never the user's fault).
#define CAMPELO_CHECK(condition)                                                      \
  do {                                                                                \
    if (!(condition))                                                                 \
      throw std::logic_error(std::string(__FILE__) + ":" + std::to_string(__LINE__) + \
                             ": check failed: " #condition);                          \
  } while (0)
