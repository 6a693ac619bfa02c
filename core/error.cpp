#include "core/error.h"

#include <exception>
#include <iostream>
#include <mutex>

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
  } catch (const std::exception& e) {
    err << "campelo: internal error: " << e.what() << "\n";
    return 3;
  } catch (...) {
    err << "campelo: internal error: unknown exception\n";
    return 3;
  }
}

}  // namespace campelo
