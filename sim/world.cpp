#include "sim/world.hpp"

#include <box2d/box2d.h>
#include <box2d/b2_distance.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace ramp::sim {

namespace {

constexpr std::uintptr_t kWallTag = std::numeric_limits<std::uintptr_t>::max() - 1;
constexpr std::uintptr_t kEdgeTag = std::numeric_limits<std::uintptr_t>::max() - 2;
constexpr float kDensity = 60.0f;     ///< [kg/m^2]: an octagon of R = 0.2 m weighs 6.8 kg
constexpr float kFriction = 0.3f;
constexpr double kWallThickness = 0.1;  ///< [m]

b2Vec2 cross(double w, const b2Vec2& r) { return b2Vec2(static_cast<float>(-w * r.y), static_cast<float>(w * r.x)); }

/// Move every edge of a convex CCW polygon inward by r, so that Box2D's skin of radius r
/// around the shrunk polygon matches the footprint (corners rounded by r).
std::vector<Vec2> inset_polygon(const std::vector<Vec2>& p, double r) {
  const std::size_t n = p.size();
  std::vector<Vec2> normal(n), out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = p[(i + 1) % n] - p[i];
    normal[i] = Vec2(e.y(), -e.x()).normalized();  // outward for CCW
  }
  for (std::size_t i = 0; i < n; ++i) {
    // Vertex i joins edges i-1 and i: intersect their offset lines n.x = n.p - r.
    const Vec2& n0 = normal[(i + n - 1) % n];
    const Vec2& n1 = normal[i];
    const double c0 = n0.dot(p[i]) - r, c1 = n1.dot(p[i]) - r;
    const double det = n0.x() * n1.y() - n0.y() * n1.x();
    if (std::abs(det) < 1e-12) return p;
    out[i] = Vec2((c0 * n1.y() - c1 * n0.y()) / det, (n0.x() * c1 - n1.x() * c0) / det);
  }
  // Reject an inset that flipped or collapsed an edge.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = out[(i + 1) % n] - out[i];
    if (e.dot(p[(i + 1) % n] - p[i]) <= 4.0 * b2_linearSlop * b2_linearSlop) return p;
  }
  return out;
}

}  // namespace

class World::ContactListener : public b2ContactListener {
 public:
  explicit ContactListener(World& w) : world_(w) {}
  void BeginContact(b2Contact* c) override {
    const std::uintptr_t a = c->GetFixtureA()->GetBody()->GetUserData().pointer;
    const std::uintptr_t b = c->GetFixtureB()->GetBody()->GetUserData().pointer;
    if (a == 1) record(b);
    else if (b == 1) record(a);
  }

 private:
  void record(std::uintptr_t other) {
    Contact ct;
    ct.t = world_.time_ + world_.dt_;
    if (other == kWallTag) {
      ct.name = "wall";
    } else if (other == kEdgeTag) {
      ct.name = "edge";
    } else {
      ct.other = static_cast<int>(other - 1);
      ct.name = world_.bodies_[ct.other].name;
    }
    world_.new_contacts_.push_back(ct);
  }
  World& world_;
};

World::World(const Scenario& sc, const PlantOptions& opt)
    : world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      listener_(std::make_unique<ContactListener>(*this)),
      dt_(1.0 / sc.sim.physics_hz) {
  world_->SetAllowSleeping(false);
  world_->SetContactListener(listener_.get());
  bodies_.reserve(1 + sc.obstacles.size());
  add_body("robot", sc.robot.shape, sc.robot.start, false, sc.robot.limits, sc.robot.wheel_base,
           opt.motion_error ? sc.robot.motion_error : MotionError{}, Rng::stream(sc.seed, 1));
  if (!opt.robot_body) bodies_[0].body->SetEnabled(false);
  for (const auto& o : sc.obstacles)
    add_body(o.name, o.shape, o.start, o.is_static, o.limits, sc.robot.wheel_base, MotionError{}, Rng(0));

  const double w = sc.world.size[0], h = sc.world.size[1], t = kWallThickness;
  const double m = sc.world.walls ? 0.0 : sc.world.margin;
  const char* what = sc.world.walls ? "wall" : "edge";
  // Four boxes whose inner faces lie on the border of the region grown by m.
  add_wall(what, -m - t / 2, h / 2, t / 2, h / 2 + m + t);
  add_wall(what, w + m + t / 2, h / 2, t / 2, h / 2 + m + t);
  add_wall(what, w / 2, -m - t / 2, w / 2 + m + t, t / 2);
  add_wall(what, w / 2, h + m + t / 2, w / 2 + m + t, t / 2);
}

World::~World() {
  world_->SetContactListener(nullptr);
}

void World::add_body(const std::string& name, const Shape& shape, const Pose& start, bool is_static,
                     const Limits& limits, double wheel_base, const MotionError& error, Rng rng) {
  b2BodyDef def;
  def.type = is_static ? b2_staticBody : b2_dynamicBody;
  def.position.Set(static_cast<float>(start.x), static_cast<float>(start.y));
  def.angle = static_cast<float>(start.theta);
  def.userData.pointer = bodies_.size() + 1;
  b2Body* body = world_->CreateBody(&def);

  b2FixtureDef fd;
  fd.density = kDensity;
  fd.friction = kFriction;
  fd.restitution = 0.0f;
  b2CircleShape circle;
  b2PolygonShape poly;
  if (shape.kind == Shape::Kind::circle) {
    circle.m_radius = static_cast<float>(shape.radius);
    fd.shape = &circle;
  } else {
    const auto verts = inset_polygon(shape.vertices(), b2_polygonRadius);
    b2Vec2 v[b2_maxPolygonVertices];
    const int n = static_cast<int>(std::min<std::size_t>(verts.size(), b2_maxPolygonVertices));
    for (int i = 0; i < n; ++i) v[i].Set(static_cast<float>(verts[i].x()), static_cast<float>(verts[i].y()));
    poly.Set(v, n);
    fd.shape = &poly;
  }
  body->CreateFixture(&fd);

  Body b;
  b.name = name;
  b.body = body;
  b.is_static = is_static;
  b.footprint = shape.footprint();
  if (!is_static) b.drive = std::make_unique<DiffDrive>(limits, wheel_base, error, rng);
  bodies_.push_back(std::move(b));
}

void World::add_wall(const std::string& name, double cx, double cy, double hw, double hh) {
  b2BodyDef def;
  def.type = b2_staticBody;
  def.position.Set(static_cast<float>(cx), static_cast<float>(cy));
  def.userData.pointer = name == "wall" ? kWallTag : kEdgeTag;
  b2Body* body = world_->CreateBody(&def);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(hw), static_cast<float>(hh));
  body->CreateFixture(&box, 0.0f);
  boundaries_.push_back(body);
}

BodyKinematics World::kinematics(int i) const {
  const b2Body* b = bodies_[i].body;
  const b2Vec2 p = b->GetPosition();
  const double th = b->GetAngle();
  const b2Vec2 vo = b->GetLinearVelocityFromLocalPoint(b2Vec2(0.0f, 0.0f));
  const double c = std::cos(th), s = std::sin(th);
  BodyKinematics k;
  k.pose = {p.x, p.y, wrap_angle(th)};
  k.v = vo.x * c + vo.y * s;
  k.lateral = -vo.x * s + vo.y * c;
  k.w = b->GetAngularVelocity();
  return k;
}

bool World::in_contact(int i) const {
  for (const b2ContactEdge* e = bodies_[i].body->GetContactList(); e; e = e->next)
    if (e->contact->IsTouching()) return true;
  return false;
}

void World::step(const std::vector<Twist>& commands) {
  new_contacts_.clear();
  // Drive: impulses at the centre of mass that take the body origin (the axle centre) to the
  // commanded forward speed and turn rate, each change capped by the acceleration limits.
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    Body& bd = bodies_[i];
    if (bd.is_static || !bd.body->IsEnabled()) continue;
    b2Body* b = bd.body;
    const BodyKinematics k = kinematics(static_cast<int>(i));
    const Limits& lim = bd.drive->limits();
    const Twist target = bd.drive->achieved(i < commands.size() ? commands[i] : Twist{}, time_);
    const double v = k.v + std::clamp(target.v - k.v, -lim.a * dt_, lim.a * dt_);
    const double w = k.w + std::clamp(target.w - k.w, -lim.alpha * dt_, lim.alpha * dt_);
    const double th = b->GetAngle();
    const double lat = in_contact(static_cast<int>(i)) ? k.lateral : 0.0;
    const b2Vec2 vo(static_cast<float>(v * std::cos(th) - lat * std::sin(th)),
                    static_cast<float>(v * std::sin(th) + lat * std::cos(th)));
    const b2Vec2 r = b->GetWorldCenter() - b->GetPosition();
    const b2Vec2 vcm = vo + cross(w, r);
    b->ApplyLinearImpulseToCenter(b->GetMass() * (vcm - b->GetLinearVelocity()), true);
    const float inertia_cm = b->GetInertia() - b->GetMass() * b2Dot(b->GetLocalCenter(), b->GetLocalCenter());
    b->ApplyAngularImpulse(inertia_cm * static_cast<float>(w - b->GetAngularVelocity()), true);
  }

  world_->Step(static_cast<float>(dt_), 8, 3);
  ++steps_;
  time_ = steps_ * dt_;

  // Rolling constraint: cancel the sideways velocity the step's rotation left, unless touching.
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    Body& bd = bodies_[i];
    if (bd.is_static || !bd.body->IsEnabled() || in_contact(static_cast<int>(i))) continue;
    b2Body* b = bd.body;
    const BodyKinematics k = kinematics(static_cast<int>(i));
    const double th = b->GetAngle();
    const b2Vec2 vo(static_cast<float>(k.v * std::cos(th)), static_cast<float>(k.v * std::sin(th)));
    const b2Vec2 r = b->GetWorldCenter() - b->GetPosition();
    const b2Vec2 vcm = vo + cross(b->GetAngularVelocity(), r);
    b->ApplyLinearImpulseToCenter(b->GetMass() * (vcm - b->GetLinearVelocity()), true);
  }
}

double World::robot_clearance() const {
  const b2Body* robot = bodies_[0].body;
  const b2Fixture* rf = robot->GetFixtureList();
  b2DistanceInput in;
  in.proxyA.Set(rf->GetShape(), 0);
  in.transformA = robot->GetTransform();
  in.useRadii = true;
  double best = std::numeric_limits<double>::infinity();
  auto measure = [&](const b2Body* other) {
    for (const b2Fixture* f = other->GetFixtureList(); f; f = f->GetNext()) {
      in.proxyB.Set(f->GetShape(), 0);
      in.transformB = other->GetTransform();
      b2SimplexCache cache;
      cache.count = 0;
      b2DistanceOutput out;
      b2Distance(&out, &cache, &in);
      best = std::min(best, static_cast<double>(out.distance));
    }
  };
  for (std::size_t i = 1; i < bodies_.size(); ++i) measure(bodies_[i].body);
  for (const b2Body* b : boundaries_) measure(b);
  return best;
}

}  // namespace ramp::sim
