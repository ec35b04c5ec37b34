// vn::uav::Physics: the Bullet world a drone flies in — a vn::uav::World's bodies, static or moved
// along their paths as kinematic bodies, plus the dynamic bodies added to it (the drone),
// stepped at a fixed rate, with the contact and ray queries the envs and world generators
// need. Gravity points down: +z in NED.
//
// Moving bodies only touch dynamic ones (Bullet does not collide kinematic bodies with
// static or kinematic ones), so only those that can reach a dynamic body are simulated: a
// moving body whose stretch of path (10 m at most) passes nowhere near one is taken out of
// the Bullet world until it comes near again, and costs nothing. Contacts are the same as
// if every body were moved at every step; a city's traffic then costs a few bodies' worth,
// not all of it, 240 times per agent step.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

#include <vn/uav/world.hpp>

class btBroadphaseInterface;
class btCollisionConfiguration;
class btCollisionDispatcher;
class btCollisionObject;
class btCollisionShape;
class btDiscreteDynamicsWorld;
class btRigidBody;
class btSequentialImpulseConstraintSolver;

namespace vn::uav {

inline constexpr double gravity = 9.81;  // m/s²

class Physics {
 public:
  explicit Physics(const World& world);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  // Another world's bodies in place of this one's, for an env that draws its world per
  // episode: the Bullet world, its broadphase and solver, and the dynamic bodies stay. Then
  // as a newly built Physics of `world`, with the dynamic bodies added after it; restart()
  // before the next episode.
  void load(const World& world);

  // A dynamic body someone else owns (the drone). remove() before it is destroyed.
  void add(btRigidBody& body);
  void remove(btRigidBody& body);

  // Back to the start of an episode: time `start` (s) of the moving bodies' loops — 0 puts
  // them at their first waypoints — the solver's state cleared, so an episode repeats bit
  // for bit.
  void restart(double start = 0);

  // Moves the moving bodies within reach of a dynamic body to where they are at
  // time() + dt, then one Bullet step of dt.
  void step(double dt);
  double time() const { return time_; }

  // Whether `body` touches (or penetrates) any other body after the last step.
  bool touching(const btCollisionObject& body) const;

  // The queries below are for a world as it is built, moving bodies where they are at time
  // 0, as world generators and envs ask them: after restart() or step(), the moving bodies
  // out of reach of every dynamic body are not in it.

  // Distance from `from` to the first surface on the segment to `to`; nothing if it is free.
  std::optional<double> first_hit(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;

  // Whether no body of the world (static or moving; not the drone) comes within `radius`
  // of `point`.
  bool clear(const Eigen::Vector3d& point, double radius) const;

 private:
  struct Moving {
    Body body;
    btRigidBody* rigid;
    double perimeter;
    // The loop in stretches of at most 10 m: arc[i] is where stretch i starts along it (m),
    // arc.back() the perimeter; stretches[i] what the body sweeps along stretch i.
    std::vector<double> arc;
    std::vector<Eigen::AlignedBox3d> stretches;
    double reach;              // its bounding radius (m)
    std::size_t stretch = 0;   // the stretch it is on
    double stretch_until = 0;  // the time (s) it leaves that stretch
    bool awake = false;        // in the Bullet world
  };
  void add_bodies(const World& world);
  void remove_bodies();
  void find_stretch(Moving& m) const;
  void place(Moving& m);
  bool anchor_dynamic();
  bool within_reach(const Moving& m) const;
  void enter_or_leave(Moving& m, bool near);
  void place_moving();

  std::unique_ptr<btCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<Moving> moving_;
  std::vector<btRigidBody*> dynamic_;
  // Where each dynamic body's centre was when the moving bodies were last sorted into those
  // within its reach and the rest, and its bounding radius.
  std::vector<Eigen::Vector3d> anchors_;
  std::vector<double> radii_;
  double time_ = 0;
};

}  // namespace vn::uav
