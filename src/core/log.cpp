#include "core/log.h"

#include <atomic>
#include <cstdio>

namespace likeness {
namespace {
std::atomic<int> gLevel{static_cast<int>(LogLevel::Warning)};

void emit(LogLevel level, const char* prefix, const std::string& message) {
    if (static_cast<int>(level) <= gLevel.load()) std::fprintf(stderr, "%s%s\n", prefix, message.c_str());
}
}  // namespace

void setLogLevel(LogLevel level) { gLevel = static_cast<int>(level); }
LogLevel logLevel() { return static_cast<LogLevel>(gLevel.load()); }

void logWarning(const std::string& message) { emit(LogLevel::Warning, "warning: ", message); }
void logInfo(const std::string& message) { emit(LogLevel::Info, "", message); }
void logDebug(const std::string& message) { emit(LogLevel::Debug, "debug: ", message); }

}  // namespace likeness
