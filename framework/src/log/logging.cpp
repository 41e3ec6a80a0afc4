#include "orfield/log/logging.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <array>

namespace orfield::log {

std::shared_ptr<spdlog::logger> makeLogger(const std::string& name,
                                           spdlog::level::level_enum level) {
  auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto logger = std::make_shared<spdlog::logger>(name, sink);
  logger->set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
  logger->set_level(level);
  return logger;
}

std::shared_ptr<spdlog::logger> childLogger(const std::shared_ptr<spdlog::logger>& parent,
                                            const std::string& name) {
  if (!parent) return makeLogger(name, spdlog::level::info);
  auto child = parent->clone(name);
  child->set_level(parent->level());
  return child;
}

core::Expected<spdlog::level::level_enum> parseLevel(const std::string& name) {
  static const std::array<std::pair<const char*, spdlog::level::level_enum>, 7> levels = {{
      {"trace", spdlog::level::trace},
      {"debug", spdlog::level::debug},
      {"info", spdlog::level::info},
      {"warn", spdlog::level::warn},
      {"error", spdlog::level::err},
      {"critical", spdlog::level::critical},
      {"off", spdlog::level::off},
  }};
  for (const auto& [n, level] : levels) {
    if (name == n) return level;
  }
  return core::invalidArgument("log level '" + name +
                               "' is not one of trace, debug, info, warn, error, critical, off");
}

}  // namespace orfield::log
