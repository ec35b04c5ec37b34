#include <vn/uav/quadrotor.hpp>

#include <btBulletDynamicsCommon.h>

namespace vn::uav {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

Quadrotor::Quadrotor(Physics& physics, const QuadrotorParams& params)
    : physics_(physics), params_(params), shape_(std::make_unique<btBoxShape>(bt(params.frame / 2))) {
  btVector3 inertia;
  shape_->calculateLocalInertia(params.mass, inertia);
  inertia_ = eigen(inertia);
  btRigidBody::btRigidBodyConstructionInfo info(params.mass, nullptr, shape_.get(), inertia);
  body_ = std::make_unique<btRigidBody>(info);
  body_->setActivationState(DISABLE_DEACTIVATION);
}

Quadrotor::~Quadrotor() {
  if (placed_) physics_.remove(*body_);
}

void Quadrotor::place(const Eigen::Vector3d& position, double yaw) {
  // Out of the world and back in: Bullet drops the body's contact pairs with it.
  if (placed_) physics_.remove(*body_);
  // setCenterOfMassTransform, not setWorldTransform: it also turns the inertia tensor to the
  // new attitude, which would otherwise keep the last episode's for one physics step.
  body_->setCenterOfMassTransform(btTransform(btQuaternion(btVector3(0, 0, 1), yaw), bt(position)));
  body_->setLinearVelocity(btVector3(0, 0, 0));
  body_->setAngularVelocity(btVector3(0, 0, 0));
  body_->setInterpolationLinearVelocity(btVector3(0, 0, 0));
  body_->setInterpolationAngularVelocity(btVector3(0, 0, 0));
  body_->clearForces();
  physics_.add(*body_);
  placed_ = true;
}

void Quadrotor::apply(double thrust, const Eigen::Vector3d& torque) {
  const Eigen::Quaterniond q = orientation();
  const Eigen::Vector3d up_thrust = q * Eigen::Vector3d(0, 0, -thrust);
  body_->applyCentralForce(bt(up_thrust - params_.linear_drag * velocity()));
  body_->applyTorque(bt(q * torque - params_.angular_drag * angular_velocity()));
}

Eigen::Vector3d Quadrotor::position() const { return eigen(body_->getWorldTransform().getOrigin()); }

Eigen::Quaterniond Quadrotor::orientation() const {
  const btQuaternion q = body_->getWorldTransform().getRotation();
  return {q.w(), q.x(), q.y(), q.z()};
}

Eigen::Vector3d Quadrotor::velocity() const { return eigen(body_->getLinearVelocity()); }
Eigen::Vector3d Quadrotor::angular_velocity() const { return eigen(body_->getAngularVelocity()); }
bool Quadrotor::touching() const { return physics_.touching(*body_); }

Eigen::Vector3d Quadrotor::body_rates() const { return orientation().conjugate() * angular_velocity(); }

}  // namespace vn::uav
