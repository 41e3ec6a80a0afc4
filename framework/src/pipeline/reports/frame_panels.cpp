#include "orfield/pipeline/reports/frame_panels.hpp"

#include <cmath>

namespace orfield::pipeline {
namespace {

using namespace panel_colour;  // NOLINT: the overlay colours

// A panel whose body is a one-pixel-per-cell picture of the observation's grid.
FramePanel panelOf(const observe::RgbImage& cells, const core::Observation& obs) {
  return {eval::gridCanvas(observe::upscale(cells, kPanelScale), obs.geometry, kPanelScale), {}};
}

}  // namespace

std::string panelTitle(const FrameLabel& label, const std::string& what) {
  return "seq " + label.sequence + " | frame " + std::to_string(label.frame) + " | " + what +
         (label.category.empty() ? "" : " | " + label.category);
}

void drawPanelContext(eval::GridCanvas* canvas, const core::Observation& obs,
                      const core::Path& truth, std::vector<eval::LegendEntry>* legend) {
  if (obs.free_space) {
    eval::drawMaskEdge(canvas, *obs.free_space, kBlack);
    legend->push_back({"free-space edge", kBlack, eval::LineStyle::kCross});
  }
  eval::drawEgoPathOutlined(canvas, obs.route_window, kWhite, kBlack, 2, true);
  legend->push_back({"OSM route window", kWhite, eval::LineStyle::kOutlined});
  if (truth.size() >= 2) {
    eval::drawEgoPathOutlined(canvas, truth, kBlack, kWhite, 3);
    legend->push_back({"ground truth", kBlack, eval::LineStyle::kSolid});
  }
}

void drawEgoArrow(eval::GridCanvas* canvas, std::vector<eval::LegendEntry>* legend) {
  eval::drawMapArrow(&canvas->image, canvas->view, {0.0, 0.0}, M_PI / 2, kBlack, 26, 6);
  eval::drawMapArrow(&canvas->image, canvas->view, {0.0, 0.0}, M_PI / 2, kEgoYellow, 24, 3);
  legend->push_back({"ego, forward", kEgoYellow, eval::LineStyle::kOutlined});
}

observe::RgbImage composed(const FramePanel& panel) {
  return eval::composePanel(panel.canvas.image, panel.canvas.view, panel.text);
}

FramePanel fieldPanel(const FrameLabel& label, const std::string& id, const core::OrField& field,
                      const core::Observation& obs, const core::Path& truth) {
  FramePanel p{
      eval::gridCanvas(observe::fieldPicture(field, 20, kPanelScale), obs.geometry, kPanelScale),
      {}};
  eval::drawEgoPath(&p.canvas, obs.curve, kCurveGrey, 1);
  p.text.legend.push_back({"route curve", kCurveGrey, eval::LineStyle::kOutlined});
  drawPanelContext(&p.canvas, obs, truth, &p.text.legend);
  p.text.legend.push_back({"field arrows", kBlack, eval::LineStyle::kSolid});
  p.text.title = panelTitle(label, "field " + id);
  p.text.key = eval::DirectionKey::kFieldDirection;
  return p;
}

FramePanel bevPanel(const FrameLabel& label, const core::Observation& obs,
                    const core::Path& truth) {
  FramePanel p = panelOf(observe::bevPicture(obs.bev), obs);
  p.text.legend = {{"red: mean intensity", {255, 0, 0}, eval::LineStyle::kSolid},
                   {"green: max height", {0, 255, 0}, eval::LineStyle::kSolid},
                   {"blue: point density", {0, 0, 255}, eval::LineStyle::kSolid}};
  eval::drawEgoPathOutlined(&p.canvas, obs.route_window, kWhite, kBlack, 2, true);
  p.text.legend.push_back({"OSM route window", kWhite, eval::LineStyle::kOutlined});
  eval::drawEgoPath(&p.canvas, obs.curve, kCurveGrey, 1);
  p.text.legend.push_back({"route curve", kCurveGrey, eval::LineStyle::kOutlined});
  if (truth.size() >= 2) {
    eval::drawEgoPathOutlined(&p.canvas, truth, kBlack, kWhite, 3);
    p.text.legend.push_back({"ground truth", kBlack, eval::LineStyle::kSolid});
  }
  drawEgoArrow(&p.canvas, &p.text.legend);
  p.text.title = panelTitle(label, "BEV features");
  p.text.key = eval::DirectionKey::kForward;
  return p;
}

FramePanel freeSpacePanel(const FrameLabel& label, const std::string& what,
                          const core::Grid<std::uint8_t>& mask, const core::Observation& obs) {
  FramePanel p = panelOf(observe::maskPicture(mask, kFreeGreen, kNotFree), obs);
  p.text.legend = {{"free (drivable)", kFreeGreen, eval::LineStyle::kSolid},
                   {"not free (occupied or unseen)", kNotFree, eval::LineStyle::kSolid}};
  drawEgoArrow(&p.canvas, &p.text.legend);
  p.text.title = panelTitle(label, what);
  p.text.key = eval::DirectionKey::kForward;
  return p;
}

}  // namespace orfield::pipeline
