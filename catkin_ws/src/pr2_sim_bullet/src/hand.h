/**
 * @file hand.h
 * @brief Private: the gripper's Bullet bodies and their compliant-arm and finger control (not installed).
 */
#pragma once

#include "pr2_sim_bullet/world.h"

#include <BulletDynamics/ConstraintSolver/btGeneric6DofSpring2Constraint.h>
#include <btBulletDynamicsCommon.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace pr2_sim_bullet {

/**
 * @brief Palm and two fingertip bodies joined by prismatic servo joints. preStep() applies the arm's spring force
 * and the finger drives, postStep() reads the contacts and advances the move and finger states.
 */
class Hand {
 public:
  /// Adds the hand's bodies to @p world, naming them in @p names (indexed by the bodies' user index).
  Hand(btDiscreteDynamicsWorld& world, std::vector<std::string>& names, const GripperDescription& gripper,
       const HandParams& params, const Eigen::Isometry3d& pose, double time_step);
  ~Hand();
  Hand(const Hand&) = delete;
  Hand& operator=(const Hand&) = delete;

  void preStep();
  void postStep();

  void startMove(const Eigen::Isometry3d& target, double speed, bool stop_on_contact, double stop_force);
  void stopMove();
  const MoveStatus& moveStatus() const { return move_; }
  void commandFingers(double gap, double max_effort);
  FingerStatus fingerStatus() const;
  void teleport(const Eigen::Isometry3d& pose, double gap);

  Eigen::Isometry3d palmPose() const;
  Eigen::Isometry3d fingertipPose(int finger) const;
  double fingerPosition(int finger) const;
  const std::vector<FingertipContact>& fingertipContacts() const { return tip_contacts_; }
  double contactForce() const { return contact_force_; }
  /// Appends the visual parts of the palm and the fingertips at their current poses.
  void appendVisuals(std::vector<VisualPart>& out) const;

 private:
  struct Body {
    std::unique_ptr<btCompoundShape> shape;
    std::vector<std::unique_ptr<btCollisionShape>> parts;
    std::unique_ptr<btDefaultMotionState> motion;
    std::unique_ptr<btRigidBody> body;
  };
  void makeBody(Body& b, const LinkDescription& link, double mass, const btVector3* inertia, double friction,
                const Eigen::Isometry3d& pose, std::vector<std::string>& names);
  void place(Body& b, const Eigen::Isometry3d& pose);
  double fingerSpeed(int finger) const;
  /// Commanded palm pose of the current move at the current time.
  Eigen::Isometry3d commanded() const;
  void holdHere();

  std::string nameOf(const btCollisionObject* body) const;

  btDiscreteDynamicsWorld& world_;
  const std::vector<std::string>& names_;  // the world's body names, by user index
  const GripperDescription gripper_;
  const HandParams params_;
  const double dt_;
  Body palm_;
  std::array<Body, 2> tips_;
  std::array<std::unique_ptr<btGeneric6DofSpring2Constraint>, 2> joints_;
  std::array<btJointFeedback, 2> feedback_;

  // The move: straight line from start_ to goal_ over duration_, elapsed_ so far.
  Eigen::Isometry3d start_ = Eigen::Isometry3d::Identity(), goal_ = Eigen::Isometry3d::Identity();
  double duration_ = 0, elapsed_ = 0, unreached_time_ = 0;
  bool stop_on_contact_ = false;
  double stop_force_ = 0;
  MoveStatus move_;

  double finger_target_ = 0, finger_effort_ = 0, stall_time_ = 0, mean_speed_ = 0, mean_effort_ = 0;
  std::vector<FingertipContact> tip_contacts_;
  double contact_force_ = 0;
};

}  // namespace pr2_sim_bullet
