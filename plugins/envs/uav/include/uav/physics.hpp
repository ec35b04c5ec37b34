// uav::Physics: the Bullet world a drone flies in — a uav::World's bodies, static or moved
// along their paths as kinematic bodies, plus the dynamic bodies added to it (the drone),
// stepped at a fixed rate, with the contact and ray queries the envs and world generators
// need. Gravity points down: +z in NED.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "uav/world.hpp"

class btBroadphaseInterface;
class btCollisionConfiguration;
class btCollisionDispatcher;
class btCollisionObject;
class btCollisionShape;
class btDiscreteDynamicsWorld;
class btRigidBody;
class btSequentialImpulseConstraintSolver;

namespace uav {

inline constexpr double gravity = 9.81;  // m/s²

class Physics {
 public:
  explicit Physics(const World& world);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  // A dynamic body someone else owns (the drone). remove() before it is destroyed.
  void add(btRigidBody& body);
  void remove(btRigidBody& body);

  // Back to the start of an episode: time 0, moving bodies at their first waypoints, the
  // solver's state cleared, so an episode repeats bit for bit.
  void restart();

  // Moves the moving bodies to where they are at time() + dt, then one Bullet step of dt.
  void step(double dt);
  double time() const { return time_; }

  // Whether `body` touches (or penetrates) any other body after the last step.
  bool touching(const btCollisionObject& body) const;

  // Distance from `from` to the first surface on the segment to `to`; nothing if it is free.
  std::optional<double> first_hit(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;

  // Whether no body comes within `radius` of `point`.
  bool clear(const Eigen::Vector3d& point, double radius) const;

 private:
  struct Moving {
    Body body;
    btRigidBody* rigid;
  };
  void place_moving(double t);

  std::unique_ptr<btCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<Moving> moving_;
  double time_ = 0;
};

}  // namespace uav
