// Logging: one spdlog logger per run (the compiled spdlog shared library, so that every binary
// shares one implementation), handed to plugins through their context as a named child that
// writes to the same sinks. OMPL's console output can be routed into it.
#pragma once

#include <spdlog/logger.h>

#include <memory>
#include <string>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::log {

// A logger named `name` writing to stderr (colour when stderr is a terminal).
ORFIELD_API std::shared_ptr<spdlog::logger> makeLogger(const std::string& name,
                                                       spdlog::level::level_enum level);

// A logger with `parent`'s sinks and level under another name (e.g. a plugin id).
ORFIELD_API std::shared_ptr<spdlog::logger> childLogger(
    const std::shared_ptr<spdlog::logger>& parent, const std::string& name);

// "trace", "debug", "info", "warn", "error", "off"; the error lists the accepted names.
ORFIELD_API core::Expected<spdlog::level::level_enum> parseLevel(const std::string& name);

// Routes OMPL's console output (OMPL_INFORM, OMPL_WARN, ...) into `logger` from now on.
ORFIELD_API void routeOmplOutput(std::shared_ptr<spdlog::logger> logger);

}  // namespace orfield::log
