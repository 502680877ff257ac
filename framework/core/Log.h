// Log: leveled messages to stderr. Quiet mode (tests) keeps warnings and errors only.
#pragma once

#include <string>

#include "Error.h"

namespace ghost::log {

enum class Level { Debug = 0, Info = 1, Warning = 2, Error = 3 };

void setLevel(Level level);
Level level();
void write(Level level, const std::string& message);

template <typename... Args>
void info(Args&&... args) {
    if (level() <= Level::Info) write(Level::Info, detail::concat(std::forward<Args>(args)...));
}
template <typename... Args>
void debug(Args&&... args) {
    if (level() <= Level::Debug) write(Level::Debug, detail::concat(std::forward<Args>(args)...));
}
template <typename... Args>
void warn(Args&&... args) {
    write(Level::Warning, detail::concat(std::forward<Args>(args)...));
}
template <typename... Args>
void error(Args&&... args) {
    write(Level::Error, detail::concat(std::forward<Args>(args)...));
}

}  // namespace ghost::log
