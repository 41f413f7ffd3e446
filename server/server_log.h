#pragma once
// The server's log: one line per message on stderr, "<UTC time> <level> <text>", filtered by
// level, safe to call from any thread.

#include <mutex>
#include <ostream>
#include <string>

namespace titan::server {

enum class LogLevel { kError = 0, kWarn = 1, kInfo = 2, kDebug = 3 };

//! The level of "error", "warn", "info" or "debug"; throws std::invalid_argument naming the
//! value otherwise.
LogLevel ParseLogLevel(const std::string& name);

class Log {
 public:
  explicit Log(LogLevel level, std::ostream& out);

  bool Enabled(LogLevel level) const { return level <= level_; }
  void Write(LogLevel level, const std::string& text);
  void Error(const std::string& text) { Write(LogLevel::kError, text); }
  void Warn(const std::string& text) { Write(LogLevel::kWarn, text); }
  void Info(const std::string& text) { Write(LogLevel::kInfo, text); }
  void Debug(const std::string& text) { Write(LogLevel::kDebug, text); }

 private:
  LogLevel level_;
  std::ostream& out_;
  std::mutex mutex_;
};

}  // namespace titan::server
