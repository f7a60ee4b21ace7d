// The Box2D world behind PhysicsScene: construction from a grid, body slots, queries.
#include "sgrl/physics_scene.h"

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "physics/free_space_index.h"
#include "physics/shape_validation.h"
#include "sgrl/detail/assert.h"
#include "sgrl/portable_math.h"

namespace sgrl {

namespace {

b2Vec2 toB2(Vec2 v) { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
Vec2 fromB2(b2Vec2 v) { return {v.x, v.y}; }

// Box2D buffers every proxy that leaves its fat AABB until the next Step; the scene is
// never stepped for dynamics, so it flushes that buffer with a zero-length step after
// this many moves (static and agent bodies never form contacts, so the step is cheap).
constexpr int kMovesPerFlush = 256;

// Most fans touch a handful of fixtures (dozens in a 1-wide maze); more than this falls
// back to per-ray tree walks.
constexpr int kMaxFanCandidates = 256;
// World units added to a ray's best distance before a farther candidate is skipped.
constexpr float kPruneMargin = 1e-3f;

}  // namespace

struct PhysicsScene::Slot {
  b2Body* body = nullptr;  // null while the slot is free
  std::uint32_t generation = 1;
  BodyKind kind = BodyKind::Obstacle;
  // Bodies stay at Box2D angle 0 (whose sinf/cosf are exact); a rotation lives in the
  // fixture's vertices (attachShape), so the shape is kept to rebuild them on a turn.
  ObstacleShape shape;
  double angle = 0.0;
};

struct PhysicsScene::Impl {
  std::unique_ptr<b2World> world = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  b2Body* mapBody = nullptr;
  b2Body* boundaryBody = nullptr;
  std::vector<Slot> slots;
  std::vector<std::uint32_t> freeSlots;  // LIFO: deterministic reuse order
  int pendingMoves = 0;
  physics::FreeSpaceIndex freeSpace;  // skips the exact disk query where nothing is near

  // Tells the free-space index where slot's body now is, as Box2D stores it (floats).
  void indexBody(std::uint32_t slot) {
    const b2Body* body = slots[slot].body;
    if (slots[slot].kind == BodyKind::Agent) {
      const b2Fixture* fixture = body->GetFixtureList();
      freeSpace.placeAgent(slot, fromB2(body->GetPosition()), fixture->GetShape()->m_radius);
      return;
    }
    physics::Bounds bounds{{HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL}};
    for (const b2Fixture* f = body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      b2AABB box;
      f->GetShape()->ComputeAABB(&box, body->GetTransform(), 0);
      bounds.min = {std::min(bounds.min.x, double{box.lowerBound.x}), std::min(bounds.min.y, double{box.lowerBound.y})};
      bounds.max = {std::max(bounds.max.x, double{box.upperBound.x}), std::max(bounds.max.y, double{box.upperBound.y})};
    }
    freeSpace.placeObstacle(slot, bounds);
  }

  void flushBroadPhase() {
    world->Step(0.0f, 0, 0);
    pendingMoves = 0;
  }
  void noteMove() {
    if (++pendingMoves >= kMovesPerFlush) flushBroadPhase();
  }

  // The b2Body to skip for handle `ignore`, or null (null / stale handle: skip nothing).
  const b2Body* bodyToIgnore(BodyId ignore) const {
    if (ignore.isNull() || ignore.index1 > slots.size()) return nullptr;
    const Slot& slot = slots[ignore.index1 - 1];
    return slot.generation == ignore.generation ? slot.body : nullptr;
  }

  // Kind and handle of whatever owns fixture.
  void describe(const b2Fixture* fixture, BodyKind& kind, BodyId& id) const {
    const b2Body* body = fixture->GetBody();
    if (body == mapBody) {
      kind = BodyKind::Map;
      id = {};
    } else if (body == boundaryBody) {
      kind = BodyKind::Boundary;
      id = {};
    } else {
      // Box2D 2.4 has no const accessor for user data; reading it changes nothing.
      const auto index1 = static_cast<std::uint32_t>(const_cast<b2Body*>(body)->GetUserData().pointer);
      const Slot& slot = slots[index1 - 1];
      kind = slot.kind;
      id = {index1, slot.generation};
    }
  }
};

namespace {

void addBoxFixture(b2Body* body, Vec2 min, Vec2 max) {
  b2PolygonShape box;
  const Vec2 half{(max.x - min.x) / 2, (max.y - min.y) / 2};
  box.SetAsBox(static_cast<float>(half.x), static_cast<float>(half.y), toB2({min.x + half.x, min.y + half.y}), 0.0f);
  b2FixtureDef def;
  def.shape = &box;
  def.density = 0.0f;
  body->CreateFixture(&def);
}

// Closest-hit callback: clips the ray at every accepted hit, skips one body.
class ClosestHit final : public b2RayCastCallback {
 public:
  explicit ClosestHit(const b2Body* ignore) : ignore_(ignore) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2& point, const b2Vec2& normal, float fraction) override {
    if (fixture->GetBody() == ignore_) return -1.0f;
    fixture_ = fixture;
    point_ = point;
    normal_ = normal;
    fraction_ = fraction;
    return fraction;
  }
  const b2Fixture* fixture() const { return fixture_; }
  b2Vec2 point() const { return point_; }
  b2Vec2 normal() const { return normal_; }
  float fraction() const { return fraction_; }

 private:
  const b2Body* ignore_;
  const b2Fixture* fixture_ = nullptr;
  b2Vec2 point_{0.0f, 0.0f};
  b2Vec2 normal_{0.0f, 0.0f};
  float fraction_ = 1.0f;
};

// Collects the fixtures whose AABB meets the query box (up to a fixed capacity), then
// orders them by the distance from the fan's origin to their AABB, so that each ray can
// stop as soon as no remaining candidate can be nearer than its best hit.
class CandidateCollector final : public b2QueryCallback {
 public:
  struct Candidate {
    const b2Fixture* fixture;
    float minDistance;  // from the origin to the fixture's AABB (skin included: conservative)
  };

  CandidateCollector(const b2Body* ignore, b2Vec2 origin) : ignore_(ignore), origin_(origin) {}
  bool ReportFixture(b2Fixture* fixture) override {
    if (fixture->GetBody() == ignore_) return true;
    if (count_ == kMaxFanCandidates) {
      overflow_ = true;
      return false;
    }
    const b2AABB& box = fixture->GetAABB(0);
    const float dx = std::max({box.lowerBound.x - origin_.x, 0.0f, origin_.x - box.upperBound.x});
    const float dy = std::max({box.lowerBound.y - origin_.y, 0.0f, origin_.y - box.upperBound.y});
    candidates_[count_++] = {fixture, std::sqrt(dx * dx + dy * dy)};
    return true;
  }
  void sortByDistance() {
    // Insertion sort: few elements, and equal keys keep their (deterministic) tree order.
    for (int i = 1; i < count_; ++i) {
      const Candidate c = candidates_[i];
      int j = i - 1;
      for (; j >= 0 && candidates_[j].minDistance > c.minDistance; --j) candidates_[j + 1] = candidates_[j];
      candidates_[j + 1] = c;
    }
  }
  bool overflow() const { return overflow_; }
  Span<const Candidate> candidates() const { return {candidates_, static_cast<std::size_t>(count_)}; }

 private:
  const b2Body* ignore_;
  b2Vec2 origin_;
  Candidate candidates_[kMaxFanCandidates] = {};
  int count_ = 0;
  bool overflow_ = false;
};

// Stops at the first fixture the open disk overlaps (exact GJK, no polygon skin).
class DiskOverlapFinder final : public b2QueryCallback {
 public:
  DiskOverlapFinder(b2Vec2 centre, float radius, const b2Body* ignore) : radius_(radius), ignore_(ignore) {
    point_.m_p = centre;
    point_.m_radius = 0.0f;
    pointProxy_.Set(&point_, 0);
    identity_.SetIdentity();
  }
  bool ReportFixture(b2Fixture* fixture) override {
    if (fixture->GetBody() == ignore_) return true;
    const b2Shape* shape = fixture->GetShape();
    b2DistanceInput input;
    input.proxyA.Set(shape, 0);
    input.proxyB = pointProxy_;
    input.transformA = fixture->GetBody()->GetTransform();
    input.transformB = identity_;
    input.useRadii = false;  // core shapes: the polygon skin must not count
    b2SimplexCache cache;
    cache.count = 0;
    b2DistanceOutput output;
    b2Distance(&output, &cache, &input);
    // Circles keep their true radius in m_radius; a polygon's m_radius is only the skin.
    const float reach = radius_ + (shape->GetType() == b2Shape::e_circle ? shape->m_radius : 0.0f);
    if (output.distance < reach) {
      hit_ = fixture;
      return false;
    }
    return true;
  }
  const b2Fixture* hit() const { return hit_; }

 private:
  b2CircleShape point_;
  b2DistanceProxy pointProxy_;
  b2Transform identity_;
  float radius_;
  const b2Body* ignore_;
  const b2Fixture* hit_ = nullptr;
};

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

Status checkPlacement(Placement placement) {
  if (!finite(placement.position) || !std::isfinite(placement.angle))
    return Error{"physics scene: body placement must be finite (got x=" + std::to_string(placement.position.x) +
                 ", y=" + std::to_string(placement.position.y) + ", angle=" + std::to_string(placement.angle) + ")"};
  return {};
}

Error staleHandle(const char* operation, BodyId body) {
  return Error{std::string("physics scene: ") + operation + ": body handle (index " + std::to_string(body.index1) +
               ", generation " + std::to_string(body.generation) +
               ") is null or stale (its body was removed); use a handle returned by addObstacle/addAgent"};
}

}  // namespace

PhysicsScene::PhysicsScene(const Grid& grid)
    : impl_(std::make_unique<Impl>()),
      width_(grid.width()),
      height_(grid.height()),
      cellSize_(grid.cellSize()),
      worldMin_(grid.origin()),
      worldMax_{grid.origin().x + grid.worldSize().x, grid.origin().y + grid.worldSize().y},
      staticRects_(mergeBlockedCells(grid)) {
  b2World& world = *impl_->world;
  world.SetAllowSleeping(false);
  b2BodyDef staticDef;
  staticDef.type = b2_staticBody;
  impl_->mapBody = world.CreateBody(&staticDef);
  impl_->boundaryBody = world.CreateBody(&staticDef);

  const Vec2 origin = grid.origin();
  const double s = grid.cellSize();
  for (const CellRect& r : staticRects_)
    addBoxFixture(impl_->mapBody, {origin.x + r.x0 * s, origin.y + r.y0 * s},
                  {origin.x + r.x1 * s, origin.y + r.y1 * s});

  if (grid.cellCount() > 0) {
    const Vec2 lo = worldMin_, hi = worldMax_;
    const double t = std::max({hi.x - lo.x, hi.y - lo.y, 1.0});
    addBoxFixture(impl_->boundaryBody, {lo.x - t, lo.y - t}, {lo.x, hi.y + t});  // left, with corners
    addBoxFixture(impl_->boundaryBody, {hi.x, lo.y - t}, {hi.x + t, hi.y + t});  // right, with corners
    addBoxFixture(impl_->boundaryBody, {lo.x, lo.y - t}, {hi.x, lo.y});          // bottom
    addBoxFixture(impl_->boundaryBody, {lo.x, hi.y}, {hi.x, hi.y + t});          // top
  }
  impl_->flushBroadPhase();
  impl_->freeSpace = physics::FreeSpaceIndex(grid);
}

PhysicsScene::~PhysicsScene() = default;
PhysicsScene::PhysicsScene(PhysicsScene&&) noexcept = default;
PhysicsScene& PhysicsScene::operator=(PhysicsScene&&) noexcept = default;

std::size_t PhysicsScene::broadPhaseShapeCount() const {
  return static_cast<std::size_t>(impl_->world->GetProxyCount());
}

const PhysicsScene::Slot* PhysicsScene::liveSlot(BodyId body) const {
  if (body.isNull() || body.index1 > impl_->slots.size()) return nullptr;
  const Slot& slot = impl_->slots[body.index1 - 1];
  return slot.body != nullptr && slot.generation == body.generation ? &slot : nullptr;
}

PhysicsScene::Slot* PhysicsScene::liveSlot(BodyId body) {
  return const_cast<Slot*>(std::as_const(*this).liveSlot(body));
}

bool PhysicsScene::contains(BodyId body) const { return liveSlot(body) != nullptr; }

std::optional<BodyKind> PhysicsScene::kindOf(BodyId body) const {
  const Slot* slot = liveSlot(body);
  if (!slot) return std::nullopt;
  return slot->kind;
}

std::optional<Placement> PhysicsScene::placementOf(BodyId body) const {
  const Slot* slot = liveSlot(body);
  if (!slot) return std::nullopt;
  return Placement{fromB2(slot->body->GetPosition()), slot->angle};
}

Result<BodyId> PhysicsScene::addObstacle(const ObstacleShape& shape, Placement placement) {
  return insertBody(BodyKind::Obstacle, shape, placement);
}

Result<BodyId> PhysicsScene::addAgent(double radius, Vec2 centre) {
  return insertBody(BodyKind::Agent, CircleShape{radius}, {centre, 0.0});
}

Result<BodyId> PhysicsScene::insertBody(BodyKind kind, const ObstacleShape& shape, Placement placement) {
  if (Status s = checkPlacement(placement); !s) return s.error();
  if (Status s = physics::validateShape(shape); !s) return s.error();

  std::uint32_t index;
  if (!impl_->freeSlots.empty()) {
    index = impl_->freeSlots.back();
    impl_->freeSlots.pop_back();
  } else {
    index = static_cast<std::uint32_t>(impl_->slots.size());
    impl_->slots.emplace_back();
  }
  Slot& slot = impl_->slots[index];

  b2BodyDef def;
  def.type = b2_staticBody;
  def.position = toB2(placement.position);
  def.userData.pointer = index + 1;
  slot.body = impl_->world->CreateBody(&def);
  slot.kind = kind;
  slot.shape = shape;
  slot.angle = placement.angle;
  physics::attachShape(slot.body, shape, placement.angle);
  impl_->indexBody(index);
  ++liveBodies_;
  impl_->noteMove();
  return BodyId{index + 1, slot.generation};
}

Status PhysicsScene::move(BodyId body, Placement placement) {
  Slot* slot = liveSlot(body);
  if (!slot) return staleHandle("move", body);
  if (Status s = checkPlacement(placement); !s) return s;
  if (placement.angle != slot->angle) {
    slot->body->DestroyFixture(slot->body->GetFixtureList());
    physics::attachShape(slot->body, slot->shape, placement.angle);
    slot->angle = placement.angle;
  }
  slot->body->SetTransform(toB2(placement.position), 0.0f);
  impl_->indexBody(body.index1 - 1);
  impl_->noteMove();
  return {};
}

Status PhysicsScene::remove(BodyId body) {
  Slot* slot = liveSlot(body);
  if (!slot) return staleHandle("remove", body);
  impl_->world->DestroyBody(slot->body);
  impl_->freeSpace.remove(body.index1 - 1);
  slot->body = nullptr;
  ++slot->generation;
  impl_->freeSlots.push_back(body.index1 - 1);
  --liveBodies_;
  return {};
}

std::optional<RayHit> PhysicsScene::rayCast(Vec2 from, Vec2 to, BodyId ignore) const {
  const b2Vec2 p1 = toB2(from), p2 = toB2(to);
  if (p1 == p2) return std::nullopt;  // Box2D rejects zero-length rays
  ClosestHit callback(impl_->bodyToIgnore(ignore));
  impl_->world->RayCast(&callback, p1, p2);
  if (!callback.fixture()) return std::nullopt;
  RayHit hit;
  const double length = portableHypot(to.x - from.x, to.y - from.y);
  hit.distance = static_cast<double>(callback.fraction()) * length;
  hit.point = fromB2(callback.point());
  hit.normal = fromB2(callback.normal());
  impl_->describe(callback.fixture(), hit.kind, hit.body);
  return hit;
}

double PhysicsScene::rayDistance(Vec2 from, Vec2 direction, double maxDistance, BodyId ignore) const {
  double distance = maxDistance;
  castFan(from, Span<const Vec2>(&direction, 1), maxDistance, ignore, Span<double>(&distance, 1),
          FanCastMethod::PerRayTree);
  return distance;
}

void PhysicsScene::castFan(Vec2 from, Span<const Vec2> directions, double maxDistance, BodyId ignore,
                           Span<double> distances, FanCastMethod method) const {
  SGRL_ASSERT(directions.size() == distances.size());
  SGRL_ASSERT(maxDistance > 0.0);
  const b2Body* ignoredBody = impl_->bodyToIgnore(ignore);
  const b2Vec2 p1 = toB2(from);

  // The end points, computed once and identically for both methods (bit-identical results).
  auto endPoint = [&](Vec2 d) { return toB2({from.x + d.x * maxDistance, from.y + d.y * maxDistance}); };

  CandidateCollector candidates(ignoredBody, p1);
  if (method == FanCastMethod::LocalCandidates) {
    b2AABB box;
    box.lowerBound = box.upperBound = p1;
    for (Vec2 d : directions) {
      const b2Vec2 p2 = endPoint(d);
      box.lowerBound = b2Min(box.lowerBound, p2);
      box.upperBound = b2Max(box.upperBound, p2);
    }
    impl_->world->QueryAABB(&candidates, box);
    if (candidates.overflow())
      method = FanCastMethod::PerRayTree;
    else
      candidates.sortByDistance();
  }

  for (std::size_t i = 0; i < directions.size(); ++i) {
    b2RayCastInput input;
    input.p1 = p1;
    input.p2 = endPoint(directions[i]);
    input.maxFraction = 1.0f;
    if (input.p1 == input.p2) {  // degenerate ray: nothing can be hit
      distances[i] = maxDistance;
      continue;
    }
    float best = 1.0f;
    bool hit = false;
    if (method == FanCastMethod::LocalCandidates) {
      const auto range = static_cast<float>(maxDistance);
      for (const auto& candidate : candidates.candidates()) {
        // Every hit on this or a later candidate is at least minDistance away; the margin
        // absorbs float rounding, so skipping never changes the result.
        if (candidate.minDistance > best * range + kPruneMargin) break;
        b2RayCastOutput output;
        input.maxFraction = best;
        if (candidate.fixture->RayCast(&output, input, 0) && output.fraction <= best) {
          best = output.fraction;
          hit = true;
        }
      }
    } else {
      ClosestHit callback(ignoredBody);
      impl_->world->RayCast(&callback, input.p1, input.p2);
      hit = callback.fixture() != nullptr;
      best = callback.fraction();
    }
    distances[i] = hit ? static_cast<double>(best) * maxDistance : maxDistance;
  }
}

std::optional<DiskContact> PhysicsScene::diskOverlap(Vec2 centre, double radius, BodyId ignore) const {
  SGRL_ASSERT(radius > 0.0);
  const b2Body* ignored = impl_->bodyToIgnore(ignore);
  // Most disks of a crowd's moves are far from everything: proven cheaply, same answer.
  if (impl_->freeSpace.surelyFree(centre, radius, ignored != nullptr ? std::int64_t{ignore.index1} - 1 : -1))
    return std::nullopt;
  const b2Vec2 c = toB2(centre);
  const auto r = static_cast<float>(radius);
  DiskOverlapFinder finder(c, r, ignored);
  b2AABB box;
  box.lowerBound = c - b2Vec2(r, r);
  box.upperBound = c + b2Vec2(r, r);
  impl_->world->QueryAABB(&finder, box);
  if (!finder.hit()) return std::nullopt;
  DiskContact contact;
  impl_->describe(finder.hit(), contact.kind, contact.body);
  return contact;
}

}  // namespace sgrl
