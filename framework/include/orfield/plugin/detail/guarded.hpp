// Exception firewalls compiled into each plugin: the ORFIELD_REGISTER_* macros wrap the plugin
// class in one of these, so that no exception ever crosses the library boundary; a throw becomes
// a kInternal Status that names the plugin type and the call.
#pragma once

#include <exception>
#include <string>
#include <utility>

#include "orfield/plugin/driver.hpp"
#include "orfield/plugin/field_source.hpp"
#include "orfield/plugin/planner.hpp"

namespace orfield::plugin::detail {

template <class Fn>
core::Status guardCall(const char* type, const char* call, Fn&& fn) noexcept {
  try {
    return std::forward<Fn>(fn)();
  } catch (const std::exception& e) {
    return core::internalError(std::string("plugin '") + type + "' threw in " + call +
                               "(): " + e.what());
  } catch (...) {
    return core::internalError(std::string("plugin '") + type +
                               "' threw a non-standard exception in " + call + "()");
  }
}

template <class T, const char* kType>
class GuardedFieldSource final : public FieldSource {
 public:
  core::Status configure(const PluginContext& c) override {
    return guardCall(kType, "configure", [&] { return impl_.configure(c); });
  }
  core::Status compute(const core::Observation& o, core::OrField* f) override {
    return guardCall(kType, "compute", [&] { return impl_.compute(o, f); });
  }

 private:
  T impl_;
};

template <class T, const char* kType>
class GuardedPlanner final : public Planner {
 public:
  core::Status configure(const PluginContext& c) override {
    return guardCall(kType, "configure", [&] { return impl_.configure(c); });
  }
  core::Status plan(const PlanRequest& q, PlanResult* r) override {
    return guardCall(kType, "plan", [&] { return impl_.plan(q, r); });
  }

 private:
  T impl_;
};

template <class T, const char* kType>
class GuardedDriver final : public Driver {
 public:
  core::Status configure(const PluginContext& c) override {
    return guardCall(kType, "configure", [&] { return impl_.configure(c); });
  }
  core::Status next(core::Frame* f) override {
    return guardCall(kType, "next", [&] { return impl_.next(f); });
  }
  core::Status command(const core::Trajectory& t) override {
    return guardCall(kType, "command", [&] { return impl_.command(t); });
  }
  core::Status seek(std::int64_t index) override {
    return guardCall(kType, "seek", [&] { return impl_.seek(index); });
  }
  core::Status publish(const CycleReport& report) override {
    return guardCall(kType, "publish", [&] { return impl_.publish(report); });
  }
  std::int64_t frameCount() const override {
    try {
      return impl_.frameCount();
    } catch (...) {
      return -1;
    }
  }

 private:
  T impl_;
};

}  // namespace orfield::plugin::detail
