// Pictures of an ablation run (viz/): for a few frames, one panel per field (the field with the
// route window, its curve, the free-space edge and the ground truth), one per method (its plan
// over its field, with the tree or candidates, the route window, the free-space edge and the
// ground truth), and one with every method's path over the BEV; per sequence, the fused
// trajectory of every method against the ground truth and the OSM route. Every panel carries a
// title (sequence, frame, field or method, category), a legend, a direction key and a scale bar
// (eval/panel_picture.hpp); a method has the same colour (methodColour of its index in the run's
// pairs, reports/method_style.hpp) in every picture of the run.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "orfield/core/observation.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/core/status.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/picture.hpp"
#include "orfield/pipeline/records/result_record.hpp"
#include "orfield/pipeline/records/run_info.hpp"
#include "orfield/pipeline/settings/evaluation_settings.hpp"
#include "orfield/plugin/planner.hpp"

namespace orfield::pipeline {

class ORFIELD_API RunViz {
 public:
  // Panels for every `every`-th frame asked about (0 = none), at most `max_frames` frames.
  RunViz(std::filesystem::path dir, int every, int max_frames);

  // Whether the next evaluated frame gets panels (counts the frames asked about).
  bool wants();
  // Keeps the plan for the frame's panels; drawFrame draws it (with the frame's ground truth).
  // `field` must stay valid until drawFrame.
  void drawPlan(const std::string& sequence, std::int64_t frame, const ResultRecord& row,
                const core::OrField* field, const plugin::PlanResult& result,
                const core::Observation& observation);
  template <class FieldMap>
  void drawFrame(const std::string& sequence, std::int64_t frame,
                 const core::Observation& observation, const core::Path& truth,
                 const FieldMap& fields, const std::vector<ResultRecord>& rows) {
    std::map<std::string, const core::OrField*> f;
    for (const auto& [id, result] : fields) {
      if (result.status.isOk()) f[id] = &result.field;
    }
    drawFrameImpl(sequence, frame, observation, truth, f, rows);
  }

 private:
  void drawFrameImpl(const std::string& sequence, std::int64_t frame,
                     const core::Observation& observation, const core::Path& truth,
                     const std::map<std::string, const core::OrField*>& fields,
                     const std::vector<ResultRecord>& rows);
  void note(const core::Status& status);
  void drawPlanPanel(const std::string& tag, const core::Observation& observation,
                     const core::Path& truth, const ResultRecord& row, const core::OrField* field,
                     const plugin::PlanResult& result);

  struct PendingPlan {
    ResultRecord row;
    const core::OrField* field = nullptr;
    plugin::PlanResult result;
  };
  std::vector<PendingPlan> pending_;

  std::filesystem::path dir_;
  int every_, max_frames_;
  int asked_ = 0, drawn_ = 0;
  bool warned_ = false;
};

// Per sequence: fuses every method's plans over time (evaluation.fusion) and draws them with the
// ground truth (the ego poses) and the OSM route (route_<seq>.csv). Returns a markdown section
// with the fused trajectories' mean distance to the ground truth per method.
ORFIELD_API core::Expected<std::string> writeSequencePictures(
    const std::filesystem::path& dir, const std::vector<ResultRecord>& records, const RunInfo& info,
    const EvaluationSettings& settings);

}  // namespace orfield::pipeline
