// A planner that throws: in its constructor (NEG_THROW_IN_CONSTRUCTOR) or in every plan() call.
// Also built with a foreign EIGEN_MAX_ALIGN_BYTES to test the fingerprint check.
#include <stdexcept>

#include "orfield/plugin/register.hpp"

namespace negative {

class ThrowingPlanner : public orfield::plugin::Planner {
 public:
  ThrowingPlanner() {
#ifdef NEG_THROW_IN_CONSTRUCTOR
    throw std::runtime_error("constructor failure on purpose");
#endif
  }
  orfield::core::Status configure(const orfield::plugin::PluginContext&) override {
    return orfield::core::Status::ok();
  }
  orfield::core::Status plan(const orfield::plugin::PlanRequest&,
                             orfield::plugin::PlanResult*) override {
    throw std::runtime_error("plan failure on purpose");
  }
};

}  // namespace negative

ORFIELD_REGISTER_PLANNER(negative::ThrowingPlanner, NEG_TYPE, "Throws on purpose (test plugin)");
