#include "core/error.h"

#include <cerrno>
#include <exception>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <new>
#include <nlohmann/json.hpp>

namespace campelo {
namespace {

std::mutex& SinkMutex() {
  static std::mutex mutex;
  return mutex;
}

WarningSink& Sink() {
  static WarningSink sink = [](const std::string& message) {
    std::cerr << "campelo: warning: " << message << "\n";
  };
  return sink;
}

}  // namespace

void Warn(const std::string& message) {
  std::lock_guard<std::mutex> lock(SinkMutex());
  if (Sink()) Sink()(message);
}

WarningSink SetWarningSink(WarningSink sink) {
  std::lock_guard<std::mutex> lock(SinkMutex());
  WarningSink previous = std::move(Sink());
  Sink() = std::move(sink);
  return previous;
}

int ExitCodeForCurrentException(std::ostream& err,
                                const std::function<std::string(const std::string&)>& rewrite) {
  try {
    throw;
  } catch (const InputError& e) {
    err << "campelo: error: " << (rewrite ? rewrite(e.what()) : std::string(e.what())) << "\n";
    return 2;
  } catch (const EnvironmentError& e) {
    err << "campelo: error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    // What was asked does not fit this machine: the user can ask less.
    err << "campelo: error: not enough memory for what was asked (a smaller --size, a smaller "
           "image or mesh, or more memory)\n";
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path that crosses a file or names a folder is the user's to fix (2); a read-only or
    // full disk, or a permission, is the machine's (1).
    const int code = e.code().value();
    const bool the_path = code == ENOTDIR || code == EISDIR || code == EEXIST ||
                          code == ENAMETOOLONG || code == ELOOP || code == ENOENT;
    err << "campelo: error: " << (e.path1().empty() ? std::string("a file") : e.path1().string())
        << ": " << e.code().message() << "\n";
    return the_path ? 2 : 1;
  } catch (const nlohmann::json::type_error& e) {
    if (e.id != 316) {
      err << "campelo: internal error: " << e.what() << "\n";
      return 3;
    }
    // Every text read from a user's file is checked for UTF-8 on reading; what is left is a
    // file name, which JSON output cannot carry.
    err << "campelo: error: a file name that is not UTF-8 cannot go into JSON output; rename "
           "the file ("
        << e.what() << ")\n";
    return 2;
  } catch (const std::exception& e) {
    err << "campelo: internal error: " << e.what() << "\n";
    return 3;
  } catch (...) {
    err << "campelo: internal error: unknown exception\n";
    return 3;
  }
}

}  // namespace campelo
