// Routes OMPL's console (ompl::msg) into an spdlog logger. Kept in its own file so that only this
// translation unit includes OMPL.
#include <ompl/util/Console.h>

#include <mutex>

#include "orfield/log/logging.hpp"

namespace orfield::log {
namespace {

class SpdlogOutputHandler : public ompl::msg::OutputHandler {
 public:
  explicit SpdlogOutputHandler(std::shared_ptr<spdlog::logger> logger)
      : logger_(std::move(logger)) {}

  void log(const std::string& text, ompl::msg::LogLevel level, const char* filename,
           int line) override {
    switch (level) {
      case ompl::msg::LOG_DEV2:
      case ompl::msg::LOG_DEV1:
      case ompl::msg::LOG_DEBUG:
        logger_->debug("[ompl] {} ({}:{})", text, filename, line);
        break;
      case ompl::msg::LOG_INFO:  // per-call chatter ("Created 391 new states"): debug level
        logger_->debug("[ompl] {}", text);
        break;
      case ompl::msg::LOG_WARN:
        logger_->warn("[ompl] {}", text);
        break;
      case ompl::msg::LOG_ERROR:
        logger_->error("[ompl] {}", text);
        break;
      case ompl::msg::LOG_NONE:
        break;
    }
  }

 private:
  std::shared_ptr<spdlog::logger> logger_;
};

}  // namespace

void routeOmplOutput(std::shared_ptr<spdlog::logger> logger) {
  // OMPL keeps a raw pointer to its handler: the handler lives for the rest of the process.
  static std::mutex mutex;
  static std::unique_ptr<SpdlogOutputHandler> handler;
  std::lock_guard<std::mutex> lock(mutex);
  auto next = std::make_unique<SpdlogOutputHandler>(std::move(logger));
  ompl::msg::useOutputHandler(next.get());
  ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);  // spdlog's level does the filtering
  static std::vector<std::unique_ptr<SpdlogOutputHandler>> retired;
  if (handler) retired.push_back(std::move(handler));
  handler = std::move(next);
}

}  // namespace orfield::log
