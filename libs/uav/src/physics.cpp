#include <vn/uav/physics.hpp>

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vn::uav {
namespace {

// m: how far beyond its bounding sphere a dynamic body is looked for. One physics step
// moves a drone a few centimetres; Bullet keeps contact points within a few centimetres more.
constexpr double kReachMargin = 1;
// m: how far a dynamic body goes before the moving bodies are sorted again; until then, the
// reach looked for is this much larger. Only a moving body that enters a new stretch of its
// path is looked at between two sortings.
constexpr double kSlack = 2;
// m: the longest stretch of a path looked at as one: a body is simulated while the stretch
// it is on comes within reach of a dynamic body.
constexpr double kPiece = 10;

btVector3 bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

// The box from `low` to `high`, grown by `by` on every side.
Eigen::AlignedBox3d around(const Eigen::Vector3d& low, const Eigen::Vector3d& high, double by) {
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(by);
  return {low - margin, high + margin};
}

std::unique_ptr<btCollisionShape> make_shape(const Body& body) {
  const Eigen::Vector3d half = body.size / 2;
  switch (body.shape) {
    case Shape::box:
      return std::make_unique<btBoxShape>(bt(half));
    case Shape::cylinder:
      return std::make_unique<btCylinderShapeZ>(bt(half));
    case Shape::sphere:
      return std::make_unique<btSphereShape>(half.x());
    case Shape::cone:
      return std::make_unique<btConeShapeZ>(half.x(), body.size.z());
  }
  return nullptr;
}

btTransform transform(const Body& body, const Pose& pose) {
  btQuaternion rotation(btVector3(0, 0, 1), pose.yaw);
  // Bullet's cone has its apex on +z, which is down in NED: turn it over.
  if (body.shape == Shape::cone) rotation *= btQuaternion(btVector3(1, 0, 0), std::numbers::pi);
  return btTransform(rotation, bt(pose.position));
}

// Bullet's default pools hold 4096 contact manifolds and 4096 collision algorithms,
// megabytes written page by page when a world is made: most of what generating a world
// cost (a generator probes its route with a Physics of its own). A drone has a few
// contacts; a pool that fills up takes more from the heap.
btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 64;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 64;
  return info;
}

}  // namespace

Physics::Physics(const World& world)
    : configuration_(std::make_unique<btDefaultCollisionConfiguration>(small_pools())),
      dispatcher_(std::make_unique<btCollisionDispatcher>(configuration_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()),
      world_(std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                       configuration_.get())) {
  world_->setGravity(btVector3(0, 0, gravity));
  // Static bodies never move: their bounding boxes need no update at every step.
  world_->setForceUpdateAllAabbs(false);
  add_bodies(world);
}

Physics::~Physics() { remove_bodies(); }

void Physics::load(const World& world) {
  remove_bodies();
  for (btRigidBody* body : dynamic_) world_->removeRigidBody(body);
  // With no body left the broadphase starts afresh (its tree, counters and pair ids), so
  // the loaded world is, to Bullet, the newly built one: contacts come in the same order.
  broadphase_->resetPool(dispatcher_.get());
  time_ = 0;  // the moving bodies at their first waypoints, for the queries
  add_bodies(world);
  for (btRigidBody* body : dynamic_) world_->addRigidBody(body);
  anchors_.clear();
  solver_->reset();
}

void Physics::remove_bodies() {
  for (auto& body : bodies_)
    if (body->isInWorld()) world_->removeRigidBody(body.get());
  moving_.clear();
  bodies_.clear();
  shapes_.clear();
}

void Physics::add_bodies(const World& world) {
  for (const Body& body : world.bodies) {
    shapes_.push_back(make_shape(body));
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shapes_.back().get());
    info.m_startWorldTransform = transform(body, body.pose_at(0));
    bodies_.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody& rigid = *bodies_.back();
    if (body.moving()) {
      rigid.setCollisionFlags(rigid.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      rigid.setActivationState(DISABLE_DEACTIVATION);
      Moving m{body, &rigid};
      m.reach = body.size.norm() / 2;
      const auto& w = body.path.waypoints;
      m.arc.push_back(0);
      for (std::size_t i = 0; i < w.size(); ++i) {
        const Eigen::Vector3d& a = w[i];
        const Eigen::Vector3d& b = w[(i + 1) % w.size()];
        const double length = (b - a).norm();
        const int pieces = std::max(1, static_cast<int>(std::ceil(length / kPiece)));
        for (int k = 0; k < pieces; ++k) {
          const Eigen::Vector3d from = a + (b - a) * (double(k) / pieces), to = a + (b - a) * (double(k + 1) / pieces);
          m.arc.push_back(m.arc.back() + length / pieces);
          m.stretches.push_back(around(from.cwiseMin(to), from.cwiseMax(to), m.reach));
        }
      }
      m.perimeter = m.arc.back();
      moving_.push_back(std::move(m));
    } else {
      world_->addRigidBody(&rigid);
    }
  }
  // The moving bodies after every static one, where the world has them at time 0, for the
  // queries; the first step or restart() takes out those out of reach.
  for (Moving& m : moving_) {
    world_->addRigidBody(m.rigid);
    m.awake = true;
    find_stretch(m);
  }
}

void Physics::add(btRigidBody& body) {
  world_->addRigidBody(&body);
  dynamic_.push_back(&body);
}

void Physics::remove(btRigidBody& body) {
  world_->removeRigidBody(&body);
  std::erase(dynamic_, &body);
}

void Physics::find_stretch(Moving& m) const {
  if (m.perimeter == 0) {
    m.stretch_until = INFINITY;
    return;
  }
  const double s = std::fmod(m.body.path.speed * time_, m.perimeter);
  m.stretch = static_cast<std::size_t>(std::upper_bound(m.arc.begin() + 1, m.arc.end() - 1, s) - m.arc.begin() - 1);
  m.stretch_until = time_ + (m.arc[m.stretch + 1] - s) / m.body.path.speed;
}

void Physics::place(Moving& m) { m.rigid->setWorldTransform(transform(m.body, m.body.pose_at(time_))); }

// Whether a dynamic body moved more than kSlack from its anchor (or came or went); then
// every dynamic body is anchored afresh where it is.
bool Physics::anchor_dynamic() {
  const auto centre = [](const btRigidBody& body, double* radius = nullptr) {
    btVector3 local;
    btScalar r;
    body.getCollisionShape()->getBoundingSphere(local, r);
    if (radius) *radius = r;
    return eigen(body.getWorldTransform() * local);
  };
  bool moved = anchors_.size() != dynamic_.size();
  for (std::size_t i = 0; i < dynamic_.size() && !moved; ++i)
    moved = (centre(*dynamic_[i]) - anchors_[i]).norm() > kSlack;
  if (!moved) return false;
  anchors_.clear();
  radii_.clear();
  for (const btRigidBody* body : dynamic_) {
    double radius;
    anchors_.push_back(centre(*body, &radius));
    radii_.push_back(radius);
  }
  return true;
}

// Whether `m` may come within reach of a dynamic body on its stretch of path before they
// are sorted again.
bool Physics::within_reach(const Moving& m) const {
  for (std::size_t i = 0; i < anchors_.size(); ++i) {
    const double reach = radii_[i] + kReachMargin + kSlack;
    if (m.stretches[m.stretch].squaredExteriorDistance(anchors_[i]) <= reach * reach) return true;
  }
  return false;
}

void Physics::enter_or_leave(Moving& m, bool near) {
  if (near && !m.awake) {
    world_->addRigidBody(m.rigid);
    place(m);
    // Bullet derives a kinematic body's velocity from its last two transforms: from rest,
    // not from where it left the world.
    m.rigid->setInterpolationWorldTransform(m.rigid->getWorldTransform());
    m.awake = true;
  } else if (!near && m.awake) {
    // Out of reach: out of the Bullet world, whose every step goes over all its bodies.
    world_->removeRigidBody(m.rigid);
    m.awake = false;
  }
}

void Physics::place_moving() {
  if (moving_.empty()) return;
  const bool sort = anchor_dynamic();
  for (Moving& m : moving_) {
    const bool new_stretch = time_ >= m.stretch_until;
    if (new_stretch) find_stretch(m);
    if (sort || new_stretch) enter_or_leave(m, within_reach(m));
    if (m.awake) place(m);
  }
}

void Physics::restart(double start) {
  time_ = start;
  // Every moving body out of the world; the first step brings back in those within reach,
  // in the order they were given. So the order Bullet goes over its bodies in (and so the
  // order of its contacts) is the same in every episode, whatever the one before did:
  // static bodies come first and stay put (Bullet fills the place of a removed body with
  // the last one), then the dynamic ones, then the moving ones.
  for (Moving& m : moving_) {
    if (m.awake) world_->removeRigidBody(m.rigid);
    m.awake = false;
    find_stretch(m);
  }
  for (btRigidBody* body : dynamic_) world_->removeRigidBody(body);
  for (btRigidBody* body : dynamic_) world_->addRigidBody(body);
  anchors_.clear();  // sorted afresh at the first step
  solver_->reset();
}

void Physics::step(double dt) {
  time_ += dt;
  place_moving();
  // One step of exactly dt: no sub-stepping, no interpolation.
  world_->stepSimulation(dt, 0);
}

bool Physics::touching(const btCollisionObject& body) const {
  for (int i = 0; i < dispatcher_->getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = dispatcher_->getManifoldByIndexInternal(i);
    if (manifold->getBody0() != &body && manifold->getBody1() != &body) continue;
    for (int j = 0; j < manifold->getNumContacts(); ++j)
      if (manifold->getContactPoint(j).getDistance() <= 0) return true;
  }
  return false;
}

std::optional<double> Physics::first_hit(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  btCollisionWorld::ClosestRayResultCallback hit(bt(from), bt(to));
  world_->rayTest(bt(from), bt(to), hit);
  if (!hit.hasHit()) return std::nullopt;
  return (hit.m_hitPointWorld - bt(from)).length();
}

bool Physics::clear(const Eigen::Vector3d& point, double radius) const {
  struct AnyContact final : btCollisionWorld::ContactResultCallback {
    bool found = false;
    btScalar addSingleResult(btManifoldPoint& contact, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
      if (contact.getDistance() <= 0) found = true;
      return 0;
    }
  };
  btSphereShape sphere(radius);
  btCollisionObject probe;
  probe.setCollisionShape(&sphere);
  probe.setWorldTransform(btTransform(btQuaternion::getIdentity(), bt(point)));
  AnyContact contact;
  // The world's bodies, static and moving (Bullet files both as static), not the dynamic
  // ones: the drone, wherever the last episode left it, is in no start's way.
  contact.m_collisionFilterMask = btBroadphaseProxy::StaticFilter;
  world_->contactTest(&probe, contact);
  return !contact.found;
}

}  // namespace vn::uav
