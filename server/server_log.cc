#include "server/server_log.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <stdexcept>

namespace titan::server {

LogLevel ParseLogLevel(const std::string& name) {
  if (name == "error") return LogLevel::kError;
  if (name == "warn") return LogLevel::kWarn;
  if (name == "info") return LogLevel::kInfo;
  if (name == "debug") return LogLevel::kDebug;
  throw std::invalid_argument("option --log-level: '" + name +
                              "' is not error, warn, info or debug");
}

Log::Log(LogLevel level, std::ostream& out) : level_(level), out_(out) {}

void Log::Write(LogLevel level, const std::string& text) {
  if (!Enabled(level)) return;
  static constexpr const char* kNames[] = {"error", "warn", "info", "debug"};
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const long millis = static_cast<long>(
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char stamp[64];
  std::snprintf(stamp, sizeof(stamp), "%04d-%02d-%02dT%02d:%02d:%02d.%03ldZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, millis);
  const std::lock_guard lock(mutex_);
  out_ << stamp << ' ' << kNames[static_cast<int>(level)] << ' ' << text << std::endl;
}

}  // namespace titan::server
