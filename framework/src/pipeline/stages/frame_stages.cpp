#include "orfield/pipeline/stages/frame_stages.hpp"

#include "elapsed.hpp"

namespace orfield::pipeline {

FrameFields computeFields(const PluginSet& plugins, const std::vector<std::string>& ids,
                          const core::Observation& observation, const std::string& where,
                          spdlog::logger& logger) {
  FrameFields fields;
  for (const std::string& id : ids) {
    FieldResult fr;
    const auto t0 = Clock::now();
    fr.status = plugins.field(id)->compute(observation, &fr.field);
    fr.ms = msSince(t0);
    if (!fr.status.isOk()) logger.warn("{}: field {}: {}", where, id, fr.status.toString());
    fields.emplace(id, std::move(fr));
  }
  return fields;
}

const FieldResult* fieldOf(const FrameFields& fields, const std::string& id) {
  return id == "none" ? nullptr : &fields.at(id);
}

PlanOutcome planOn(plugin::Planner& planner, const core::Observation& observation,
                   const core::OrField* field, double time_budget_ms, std::uint64_t seed,
                   std::any* state) {
  plugin::PlanRequest request;
  request.observation = &observation;
  request.field = field;
  request.time_budget_ms = time_budget_ms;
  request.seed = seed;
  request.state = state;
  PlanOutcome out;
  const auto t0 = Clock::now();
  out.status = planner.plan(request, &out.result);
  out.ms = msSince(t0);
  return out;
}

std::any* PairStates::of(const std::string& field, const std::string& planner) {
  return &slots_[{field, planner}];
}

void PairStates::clear() {
  for (auto& [key, slot] : slots_) slot.reset();
}

}  // namespace orfield::pipeline
