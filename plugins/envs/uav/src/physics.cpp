#include "uav/physics.hpp"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <numbers>

namespace uav {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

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

}  // namespace

Physics::Physics(const World& world)
    : configuration_(std::make_unique<btDefaultCollisionConfiguration>()),
      dispatcher_(std::make_unique<btCollisionDispatcher>(configuration_.get())),
      broadphase_(std::make_unique<btDbvtBroadphase>()),
      solver_(std::make_unique<btSequentialImpulseConstraintSolver>()),
      world_(std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                       configuration_.get())) {
  world_->setGravity(btVector3(0, 0, gravity));
  // Static bodies never move: their bounding boxes need no update at every step.
  world_->setForceUpdateAllAabbs(false);
  for (const Body& body : world.bodies) {
    shapes_.push_back(make_shape(body));
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shapes_.back().get());
    info.m_startWorldTransform = transform(body, body.pose_at(0));
    bodies_.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody& rigid = *bodies_.back();
    if (body.moving()) {
      rigid.setCollisionFlags(rigid.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      rigid.setActivationState(DISABLE_DEACTIVATION);
      moving_.push_back({body, &rigid});
    }
    world_->addRigidBody(&rigid);
  }
}

Physics::~Physics() {
  for (auto& body : bodies_) world_->removeRigidBody(body.get());
}

void Physics::add(btRigidBody& body) { world_->addRigidBody(&body); }
void Physics::remove(btRigidBody& body) { world_->removeRigidBody(&body); }

void Physics::place_moving(double t) {
  for (Moving& m : moving_) m.rigid->setWorldTransform(transform(m.body, m.body.pose_at(t)));
}

void Physics::restart() {
  time_ = 0;
  place_moving(0);
  // Bullet derives a kinematic body's velocity from its last two transforms: start at rest.
  for (Moving& m : moving_) m.rigid->setInterpolationWorldTransform(m.rigid->getWorldTransform());
  solver_->reset();
}

void Physics::step(double dt) {
  time_ += dt;
  place_moving(time_);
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
  world_->contactTest(&probe, contact);
  return !contact.found;
}

}  // namespace uav
