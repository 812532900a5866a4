#pragma once
// Minimal levelled logging to stderr; the CLI sets the level from --quiet / --verbose.

#include <string>

namespace likeness {

enum class LogLevel { Quiet = 0, Warning = 1, Info = 2, Debug = 3 };

void setLogLevel(LogLevel level);
LogLevel logLevel();

void logWarning(const std::string& message);
void logInfo(const std::string& message);
void logDebug(const std::string& message);

}  // namespace likeness
