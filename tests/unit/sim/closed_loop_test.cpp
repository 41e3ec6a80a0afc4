// The closed-loop car and its safety driver on scripted worlds: each intervention cause is
// triggered by a scene built for it, a plan becomes active only at its stamp, the tour visits the
// town's roads and returns to its start.
#include "orfield/sim/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "orfield/sim/ego.hpp"
#include "orfield/sim/town.hpp"

namespace orfield::sim {
namespace {

core::Path line(double x0, double x1, double y = 0.0) {
  core::Path p;
  for (double x = x0; x <= x1 + 1e-9; x += 1.0) p.points.push_back({x, y});
  return p;
}

DriveWorld openWorld() {
  DriveWorld w;
  w.drivable = [](const Eigen::Vector2d&) { return true; };
  w.occupied = [](const Eigen::Vector2d&) { return false; };
  return w;
}

// Drives `seconds` commanding `plan_ego` (ego frame of the car at each 0.1 s scan).
std::vector<core::Intervention> drive(ClosedLoopDrive* d, const core::Path& plan_ego,
                                      double seconds) {
  std::vector<core::Intervention> out;
  for (double t = 0.1; t <= seconds + 1e-9; t += 0.1) {
    if (!plan_ego.empty()) d->command(plan_ego, d->pose(), d->timeS());
    const core::DriveReport r = d->advance(t);
    out.insert(out.end(), r.interventions.begin(), r.interventions.end());
    if (r.finished) break;
  }
  return out;
}

TEST(ReferenceTrack, ProjectsNearTheCurrentProgressOnARoadDrivenTwice) {
  core::Path out_and_back = line(0, 50);
  for (double x = 50; x >= 0; x -= 1.0) out_and_back.points.push_back({x, 3.0});
  const ReferenceTrack track(out_and_back);
  EXPECT_NEAR(track.lengthM(), 50 + 3 + 50, 0.6);
  // The point (10, 1.5) is 1.5 m from both passes: near progress 10 it is the outward pass.
  EXPECT_NEAR(track.project({10, 1.5}, 10.0, 15.0, 40.0).s_m, 10.0, 0.6);
  EXPECT_NEAR(track.project({10, 1.5}, 90.0, 15.0, 40.0).s_m, 93.0, 0.6);
}

TEST(ClosedLoopDrive, FollowingTheReferenceNeedsNoInterventionAndFinishes) {
  ClosedLoopDrive d({}, {}, line(0, 60), openWorld());
  const auto events = drive(&d, line(0, 30), 40.0);
  EXPECT_TRUE(events.empty());
  EXPECT_GE(d.progressM(), 57.0);  // finished: within 3 m of the end
}

TEST(ClosedLoopDrive, TracksAReferenceInAnyDirection) {
  core::Path south;  // heading -pi/2, a plan straight ahead in the car's frame
  for (double y = 0; y >= -60; y -= 1.0) south.points.push_back({5.0, y});
  ClosedLoopDrive d({}, {}, south, openWorld());
  const auto events = drive(&d, line(0, 30), 15.0);
  EXPECT_TRUE(events.empty());
  EXPECT_NEAR(d.pose().x, 5.0, 0.3);
  EXPECT_LT(d.pose().y, -30.0);
}

TEST(ClosedLoopDrive, APlanTakesEffectOnlyAtItsStamp) {
  ClosedLoopDrive d({}, {}, line(0, 60), openWorld());
  d.command(line(0, 30), d.pose(), 1.0);  // available after 1 s of latency
  d.advance(0.9);
  EXPECT_NEAR(d.pose().x, 0.0, 1e-9);  // no plan yet: standing
  d.advance(2.0);
  EXPECT_GT(d.pose().x, 0.3);
}

TEST(InterventionMonitor, LeavingTheRoadIsOffRoadAndTheCarIsPutBackAhead) {
  DriveWorld w = openWorld();
  w.drivable = [](const Eigen::Vector2d& p) { return std::abs(p.y()) < 3.0; };
  ClosedLoopDrive d({}, {}, line(0, 200), w);
  core::Path veer;  // drifts left off the 6 m wide road
  for (int i = 0; i <= 20; ++i) veer.points.push_back({1.0 * i, 0.25 * i});
  const auto events = drive(&d, veer, 8.0);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().cause, "off_road");
  EXPECT_GT(events.front().position_m.y(), 3.0);
}

TEST(InterventionMonitor, AnObstacleOnTheWayIsACollision) {
  DriveWorld w = openWorld();
  w.occupied = [](const Eigen::Vector2d& p) { return p.x() > 20 && p.x() < 22; };
  ClosedLoopDrive d({}, {}, line(0, 100), w);
  const auto events = drive(&d, line(0, 30), 20.0);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().cause, "collision");
  EXPECT_NEAR(events.front().position_m.x(), 20.0 - 3.6, 1.0);  // the front touched it
}

TEST(InterventionMonitor, AWrongBranchIsOffRoute) {
  ClosedLoopDrive d({}, {}, line(0, 100), openWorld());
  core::Path branch = line(0, 10);  // straight, then a branch to the left
  for (int i = 1; i <= 20; ++i) branch.points.push_back({10.0 + 0.5 * i, 1.0 * i});
  core::Intervention first;
  bool got = false;
  for (double t = 0.1; t <= 20 && !got; t += 0.1) {
    if (t < 0.15) d.command(branch, d.pose(), 0.0);  // the branch plan, never replaced
    const auto r = d.advance(t);
    if (!r.interventions.empty()) first = r.interventions.front(), got = true;
  }
  ASSERT_TRUE(got);
  EXPECT_EQ(first.cause, "off_route");
  EXPECT_NE(first.detail.find("from the reference"), std::string::npos);
}

TEST(InterventionMonitor, StandingStillIsNoProgressAfterTheSetTime) {
  InterventionParams p;
  p.no_progress_s = 5.0;
  ClosedLoopDrive d({}, p, line(0, 100), openWorld());
  const auto events = drive(&d, {}, 6.0);  // never a plan: the car stands
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events.front().cause, "no_progress");
  EXPECT_NEAR(events.front().stamp_s, 5.0, 0.05);
  EXPECT_NEAR(d.progressM(), p.resume_ahead_m, 0.6);  // put back a few metres ahead
}

TEST(VehicleParams, AbsurdValuesAreErrorsNamingTheKey) {
  auto bad = VehicleParams::fromYaml(YAML::Load("{max_speed_mps: 1e9}"), "scene.yaml");
  ASSERT_FALSE(bad.hasValue());
  EXPECT_NE(bad.status().message().find("vehicle.max_speed_mps"), std::string::npos);
  EXPECT_FALSE(VehicleParams::fromYaml(YAML::Load("{wheel: 2}"), "x").hasValue());
  EXPECT_FALSE(InterventionParams::fromYaml(YAML::Load("{off_route_m: -1}"), "x").hasValue());
}

TEST(TourRoute, DrivesMostRoadsAndReturnsToItsStart) {
  TownParams tp;
  tp.size_m = 200.0;
  auto town = buildTown(tp, 13);
  ASSERT_TRUE(town.hasValue()) << town.status().message();
  auto tour = planTourRoute(*town, {}, 13, 0, 3, 0.9);
  ASSERT_TRUE(tour.hasValue()) << tour.status().message();
  std::set<std::size_t> roads;
  for (const RouteLeg& l : tour->legs) roads.insert(l.road);
  EXPECT_GE(roads.size(), static_cast<std::size_t>(0.9 * town->roads.size()));
  EXPECT_LT((tour->lane_path.points.front() - tour->lane_path.points.back()).norm(), 15.0);
  EXPECT_TRUE(tour->has_u_turn);  // every town has a dead end; the tour drives in and out
  auto later = planTourRoute(*town, {}, 13, 1, 3, 0.9);  // start 1 of 3: the same tour, rotated
  ASSERT_TRUE(later.hasValue());
  EXPECT_EQ(later->legs.size(), tour->legs.size());
  EXPECT_GT((later->lane_path.points.front() - tour->lane_path.points.front()).norm(), 20.0);
}

}  // namespace
}  // namespace orfield::sim
