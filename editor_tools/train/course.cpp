#include "train/course.h"

#include <cmath>
#include <string>

#include "sgrl/distance_map.h"
#include "sgrl/mdp.h"
#include "sgrl/portable_math.h"
#include "sgrl/subgoal_graph.h"
#include "train/obstacle_drop.h"

namespace sgrl::tools {

namespace {

double cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

int sign(double v) { return (v > 0.0) - (v < 0.0); }

// q lies in the bounding box of p0-p1 (used when q is collinear with them).
bool withinBox(Vec2 p0, Vec2 p1, Vec2 q) {
  return std::min(p0.x, p1.x) <= q.x && q.x <= std::max(p0.x, p1.x) && std::min(p0.y, p1.y) <= q.y &&
         q.y <= std::max(p0.y, p1.y);
}

std::string cellText(Cell c) { return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")"; }

}  // namespace

std::vector<Vec2> boxCentres(const std::vector<Vec2>& waypoints, double minSegment) {
  std::vector<Vec2> centres;
  for (const std::size_t i : longSegments(waypoints, minSegment)) {
    const Vec2 a = waypoints[i], b = waypoints[i + 1];
    centres.push_back({(a.x + b.x) / 2.0, (a.y + b.y) / 2.0});
  }
  return centres;
}

bool segmentsIntersect(Vec2 p0, Vec2 p1, Vec2 q0, Vec2 q1) {
  const int d1 = sign(cross(q0, q1, p0)), d2 = sign(cross(q0, q1, p1));
  const int d3 = sign(cross(p0, p1, q0)), d4 = sign(cross(p0, p1, q1));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && withinBox(q0, q1, p0)) || (d2 == 0 && withinBox(q0, q1, p1)) ||
         (d3 == 0 && withinBox(p0, p1, q0)) || (d4 == 0 && withinBox(p0, p1, q1));
}

Result<Course> Course::build(const Grid& office, const CourseSettings& settings) {
  if (Status s = settings.robot.validate(); !s) return Error{s.message()};
  Result<RangeSensors> sensors = RangeSensors::create(settings.sensors);
  if (!sensors) return Error{"course: " + sensors.message()};
  if (Status s = settings.arbitration.validate(); !s) return Error{"course: " + s.message()};
  Course course;
  course.settings_ = settings;
  course.map_ = office;
  Result<DistanceMap> distances = DistanceMap::build(office);
  if (!distances) return Error{"course: " + distances.message(), distances.code()};
  course.planning_ = sgrl::planningGrid(*distances, settings.alert);
  Result<SubgoalGraph> graph = SubgoalGraph::build(course.planning_);
  if (!graph) return Error{"course: " + graph.message()};
  SubgoalQueryWorkspace workspace;
  course.plan_ = graph->findPath(settings.start, settings.goal, workspace);
  if (!course.plan_.found())
    return Error{"course: no plan from " + cellText(settings.start) + " to " + cellText(settings.goal) + ": " +
                 std::string(toString(course.plan_.status)) + "; the course needs the bundled 50 x 50 office map"};
  for (Cell c : course.plan_.waypoints) course.waypoints_.push_back(office.cellCenter(c.x, c.y));

  course.boxes_ = boxCentres(course.waypoints_, settings.minSegment);
  course.scene_ = std::make_unique<PhysicsScene>(office);
  const double half = settings.boxSide / 2.0;
  for (Vec2 centre : course.boxes_) {
    Result<BodyId> box = course.scene_->addObstacle(BoxShape{half, half}, Placement{centre, 0.0});
    if (!box) return Error{"course: " + box.message()};
  }
  course.sensors_ = std::make_unique<RangeSensors>(std::move(*sensors));

  const Vec2 first = course.waypoints_.size() > 1 ? course.waypoints_[1] : course.waypoints_[0];
  const Vec2 origin = course.waypoints_[0];
  course.start_ = {origin.x, origin.y, portableAtan2(first.y - origin.y, first.x - origin.x)};
  const double forwardSpeed = twist(wheelSpeeds(Action::Forward), settings.robot).linear;
  course.timeLimit_ = settings.timeFactor * course.plan_.length * office.cellSize() / forwardSpeed;
  return course;
}

Result<CourseRun> Course::run(const Policy& sa, const Policy* oa, bool recordTrajectory) const {
  std::vector<Vec2> subgoals(waypoints_.begin() + 1, waypoints_.end());
  Result<LocalPlanner> created = LocalPlanner::create(*scene_, *sensors_, settings_.robot, sa, oa, std::move(subgoals),
                                                      start_, settings_.arbitration);
  if (!created) return Error{"course: " + created.message()};
  LocalPlanner& planner = *created;
  CourseRun run;
  if (recordTrajectory) run.trajectory.push_back({start_.x, start_.y});
  const double dt = settings_.robot.decisionInterval;
  while (!planner.finished()) {
    if (static_cast<double>(planner.decisions() + 1) * dt > timeLimit_ + 1e-9) {
      run.timedOut = true;
      break;
    }
    const LocalStep step = planner.step();
    if (recordTrajectory) run.trajectory.push_back({step.to.x, step.to.y});
    if (step.collided) {
      run.collided = true;
      break;
    }
    if (segmentsIntersect({step.from.x, step.from.y}, {step.to.x, step.to.y}, settings_.finishA, settings_.finishB)) {
      run.crossed = true;
      break;
    }
  }
  run.decisions = planner.decisions();
  run.actionChanges = planner.actionChanges();
  run.oaDecisions = planner.oaDecisions();
  run.seconds = static_cast<double>(run.decisions) * dt;
  run.success = run.crossed && !run.collided;
  return run;
}

}  // namespace sgrl::tools
