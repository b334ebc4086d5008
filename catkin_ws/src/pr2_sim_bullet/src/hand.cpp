#include "hand.h"

#include "bullet_util.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

namespace pr2_sim_bullet {

namespace {

/// Rotation whose x axis is @p axis (unit): Bullet's 6-DOF joint frames slide along their x.
Eigen::Matrix3d frameWithX(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d helper = std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = helper.cross(axis).normalized();
  Eigen::Matrix3d r;
  r.col(0) = axis;
  r.col(1) = y;
  r.col(2) = axis.cross(y);
  return r;
}

Eigen::Vector3d clampNorm(const Eigen::Vector3d& v, double limit) {
  const double n = v.norm();
  return n > limit ? Eigen::Vector3d(v * (limit / n)) : v;
}

}  // namespace

Hand::Hand(btDiscreteDynamicsWorld& world, std::vector<std::string>& names, const GripperDescription& gripper,
           const HandParams& params, const Eigen::Isometry3d& pose, double time_step)
    : world_(world), names_(names), gripper_(gripper), params_(params), dt_(time_step) {
  // The palm carries the arm's effective inertia (the arm itself is not simulated, its gravity is compensated).
  const btVector3 arm_inertia(params_.arm_inertia, params_.arm_inertia, params_.arm_inertia);
  makeBody(palm_, gripper_.palm, params_.arm_mass, &arm_inertia, params_.palm_friction, pose, names);
  const double open = gripper_.maxOpening();
  for (int f = 0; f < 2; ++f) {
    const FingerDescription& fd = gripper_.fingers[f];
    const double q = std::clamp(0.5 * open, fd.lower, fd.upper);
    // The fingertips carry the finger links' and the mechanism's rotational inertia: a bare 32 mm tip has so little
    // that the joint's angular locks give way under a 50 N squeeze and the tilted pads wedge the object out.
    const btVector3 tip_inertia(params_.finger_inertia, params_.finger_inertia, params_.finger_inertia);
    makeBody(tips_[f], fd.link, fd.link.mass, &tip_inertia, params_.finger_friction,
             pose * Eigen::Translation3d(fd.axis * q) * fd.origin, names);
    // Joint frames: in the palm at the joint origin, in the fingertip at its own origin, both sliding along x = axis.
    const Eigen::Matrix3d axis_in_tip = frameWithX(fd.origin.linear().transpose() * fd.axis);
    Eigen::Isometry3d in_palm = fd.origin, in_tip = Eigen::Isometry3d::Identity();
    in_palm.linear() = fd.origin.linear() * axis_in_tip;
    in_tip.linear() = axis_in_tip;
    joints_[f] = std::make_unique<btGeneric6DofSpring2Constraint>(*palm_.body, *tips_[f].body, toBullet(in_palm),
                                                                  toBullet(in_tip));
    btGeneric6DofSpring2Constraint& j = *joints_[f];
    j.setLinearLowerLimit(btVector3(fd.lower, 0, 0));
    j.setLinearUpperLimit(btVector3(fd.upper, 0, 0));
    j.setAngularLowerLimit(btVector3(0, 0, 0));
    j.setAngularUpperLimit(btVector3(0, 0, 0));
    // Stiff joint limits: the fingertip must not tilt under a 50 N squeeze (a tilted pad wedges a can out).
    for (int axis = 0; axis < 6; ++axis) {
      j.setParam(BT_CONSTRAINT_STOP_ERP, 0.9, axis);
      j.setParam(BT_CONSTRAINT_STOP_CFM, 0.0, axis);
    }
    j.enableMotor(0, true);
    j.setJointFeedback(&feedback_[f]);
    world_.addConstraint(&j, true);
  }
  finger_target_ = open;
  finger_effort_ = std::min(gripper_.fingers[0].effort, gripper_.fingers[1].effort);
  start_ = goal_ = pose;
}

std::string Hand::nameOf(const btCollisionObject* body) const {
  const int i = body->getUserIndex();
  return i >= 0 && i < static_cast<int>(names_.size()) ? names_[i] : std::string("unknown");
}

Hand::~Hand() {
  for (auto& j : joints_) {
    if (j) world_.removeConstraint(j.get());
  }
  for (Body* b : {&palm_, &tips_[0], &tips_[1]}) {
    if (b->body) world_.removeRigidBody(b->body.get());
  }
}

void Hand::makeBody(Body& b, const LinkDescription& link, double mass, const btVector3* inertia, double friction,
                    const Eigen::Isometry3d& pose, std::vector<std::string>& names) {
  b.shape = std::make_unique<btCompoundShape>();
  for (const ShapePart& part : link.collision) {
    b.parts.push_back(makeShape(part.shape, part.size));
    b.shape->addChildShape(toBullet(part.origin), b.parts.back().get());
  }
  btVector3 local_inertia(0, 0, 0);
  if (inertia) {
    local_inertia = *inertia;
  } else {
    b.shape->calculateLocalInertia(mass, local_inertia);
  }
  b.motion = std::make_unique<btDefaultMotionState>(toBullet(pose));
  btRigidBody::btRigidBodyConstructionInfo info(mass, b.motion.get(), b.shape.get(), local_inertia);
  info.m_friction = friction;
  // Soft pads resist turning about the contact normal (a contact patch, not a point): without that a squeezed can
  // pivots about the grasp axis and walks out of the hand.
  info.m_spinningFriction = params_.pad_spinning_friction;
  b.body = std::make_unique<btRigidBody>(info);
  if (&link != &gripper_.palm) {
    // The pads are rubber: a compliant contact (spring-damper) instead of a rigid one, so a squeeze settles
    // instead of chattering between rigid impulses.
    b.body->setContactStiffnessAndDamping(params_.pad_stiffness, params_.pad_damping);
    // Friction anchors: a contact point is kept where it first touched for as long as its friction stays inside the
    // Coulomb cone, instead of being re-made each step. Without them a squeezed object creeps out of the pads under
    // a steady load (measured: a 1 kg milk carton grasped from the top off its axis slid 3-4 cm down the pads
    // during the carry to the bin and fell); with them it sticks until friction truly gives way.
    if (params_.friction_anchors)
      b.body->setCollisionFlags(b.body->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  }
  b.body->setFlags(b.body->getFlags() | BT_DISABLE_WORLD_GRAVITY);
  b.body->setGravity(btVector3(0, 0, 0));
  b.body->setActivationState(DISABLE_DEACTIVATION);
  b.body->setUserIndex(static_cast<int>(names.size()));
  names.push_back(link.name);
  world_.addRigidBody(b.body.get(), kGroupHand, btBroadphaseProxy::AllFilter & ~kGroupHand);
}

void Hand::place(Body& b, const Eigen::Isometry3d& pose) {
  const btTransform t = toBullet(pose);
  b.body->setWorldTransform(t);
  b.body->setInterpolationWorldTransform(t);
  b.motion->setWorldTransform(t);
  b.body->setLinearVelocity(btVector3(0, 0, 0));
  b.body->setAngularVelocity(btVector3(0, 0, 0));
  b.body->setInterpolationLinearVelocity(btVector3(0, 0, 0));
  b.body->setInterpolationAngularVelocity(btVector3(0, 0, 0));
  b.body->clearForces();
}

void Hand::teleport(const Eigen::Isometry3d& pose, double gap) {
  place(palm_, pose);
  for (int f = 0; f < 2; ++f) {
    const FingerDescription& fd = gripper_.fingers[f];
    const double q = std::clamp(0.5 * gap, fd.lower, fd.upper);
    place(tips_[f], pose * Eigen::Translation3d(fd.axis * q) * fd.origin);
  }
  finger_target_ = std::clamp(gap, 0.0, gripper_.maxOpening());
  start_ = goal_ = pose;
  duration_ = elapsed_ = unreached_time_ = stall_time_ = 0;
  move_ = MoveStatus();
}

void Hand::appendVisuals(std::vector<VisualPart>& out) const {
  const LinkDescription* links[3] = {&gripper_.palm, &gripper_.fingers[0].link, &gripper_.fingers[1].link};
  const Eigen::Isometry3d poses[3] = {palmPose(), fingertipPose(0), fingertipPose(1)};
  for (int l = 0; l < 3; ++l) {
    for (const ShapePart& part : links[l]->visual) {
      VisualPart v;
      v.shape = part.shape;
      v.size = part.size;
      v.pose = poses[l] * part.origin;
      v.colour = links[l]->colour;
      v.texture_seed = 0;  // the hand's own surfaces are plain
      out.push_back(v);
    }
  }
}

Eigen::Isometry3d Hand::palmPose() const { return fromBullet(palm_.body->getWorldTransform()); }

Eigen::Isometry3d Hand::fingertipPose(int finger) const {
  return fromBullet(tips_.at(finger).body->getWorldTransform());
}

double Hand::fingerPosition(int finger) const {
  const FingerDescription& fd = gripper_.fingers.at(finger);
  // Displacement of the fingertip from its zero position, along the axis, in the palm frame.
  const Eigen::Isometry3d rel = palmPose().inverse() * fingertipPose(finger);
  return fd.axis.dot(rel.translation() - fd.origin.translation());
}

double Hand::fingerSpeed(int finger) const {
  const Eigen::Vector3d axis = palmPose().linear() * gripper_.fingers.at(finger).axis;
  // Velocity of the fingertip relative to the palm point under it (the palm may be turning).
  const btVector3 rel_point =
      tips_[finger].body->getWorldTransform().getOrigin() - palm_.body->getWorldTransform().getOrigin();
  const btVector3 palm_v = palm_.body->getVelocityInLocalPoint(rel_point);
  return axis.dot(fromBullet(tips_[finger].body->getLinearVelocity() - palm_v));
}

void Hand::startMove(const Eigen::Isometry3d& target, double speed, bool stop_on_contact, double stop_force) {
  const Eigen::Matrix3d r = target.linear();
  if (!target.matrix().allFinite() || !((r * r.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-6) ||
      !(r.determinant() > 0)) {
    throw std::invalid_argument("move target must be a finite pose with a proper rotation (normalise the quaternion)");
  }
  if (!(speed > 0) || !std::isfinite(speed)) throw std::invalid_argument("move speed must be positive and finite");
  start_ = commanded();
  goal_ = target;
  const double distance = (goal_.translation() - start_.translation()).norm();
  const double angle = Eigen::AngleAxisd(goal_.linear() * start_.linear().transpose()).angle();
  duration_ = std::max(distance / std::max(speed, 1e-6), angle / std::max(params_.angular_speed, 1e-6));
  elapsed_ = unreached_time_ = 0;
  stop_on_contact_ = stop_on_contact;
  stop_force_ = stop_force > 0 ? stop_force : params_.stop_force;
  move_ = MoveStatus();
  move_.state = MoveStatus::State::kMoving;
}

void Hand::holdHere() {
  start_ = goal_ = palmPose();
  duration_ = elapsed_ = 0;
}

void Hand::stopMove() {
  holdHere();
  move_ = MoveStatus();
}

Eigen::Isometry3d Hand::commanded() const {
  const double s = duration_ > 0 ? std::min(1.0, elapsed_ / duration_) : 1.0;
  Eigen::Isometry3d c = Eigen::Isometry3d::Identity();
  c.translation() = start_.translation() + s * (goal_.translation() - start_.translation());
  c.linear() = Eigen::Quaterniond(start_.linear()).slerp(s, Eigen::Quaterniond(goal_.linear())).toRotationMatrix();
  return c;
}

void Hand::commandFingers(double gap, double max_effort) {
  if (!std::isfinite(gap) || !std::isfinite(max_effort) || max_effort < 0) {
    throw std::invalid_argument("gripper command needs a finite gap and a finite, non-negative effort");
  }
  finger_target_ = std::clamp(gap, 0.0, gripper_.maxOpening());
  finger_effort_ = std::max(0.0, max_effort);
  stall_time_ = 0;
}

FingerStatus Hand::fingerStatus() const {
  FingerStatus s;
  s.gap = fingerPosition(0) + fingerPosition(1);
  s.target = finger_target_;
  s.effort = mean_effort_;
  s.reached = std::abs(s.gap - finger_target_) <= params_.finger_tolerance;
  s.stalled = !s.reached && stall_time_ >= params_.stall_time;
  return s;
}

void Hand::preStep() {
  // Arm: a force- and torque-limited spring-damper towards the commanded pose, with the commanded velocity fed
  // forward so that a free hand tracks a moving target without lag.
  const Eigen::Isometry3d c = commanded();
  const Eigen::Isometry3d x = palmPose();
  Eigen::Vector3d v_cmd = Eigen::Vector3d::Zero(), w_cmd = Eigen::Vector3d::Zero();
  if (duration_ > 0 && elapsed_ < duration_) {
    v_cmd = (goal_.translation() - start_.translation()) / duration_;
    const Eigen::AngleAxisd turn(goal_.linear() * start_.linear().transpose());
    w_cmd = turn.axis() * (turn.angle() / duration_);
  }
  const Eigen::Vector3d v = fromBullet(palm_.body->getLinearVelocity());
  const Eigen::Vector3d w = fromBullet(palm_.body->getAngularVelocity());
  const Eigen::Vector3d force = params_.stiffness * (c.translation() - x.translation()) + params_.damping * (v_cmd - v);
  const Eigen::AngleAxisd err(c.linear() * x.linear().transpose());
  const Eigen::Vector3d torque = params_.rot_stiffness * err.angle() * err.axis() + params_.rot_damping * (w_cmd - w);
  palm_.body->applyCentralForce(toBullet(clampNorm(force, params_.max_force)));
  palm_.body->applyTorque(toBullet(clampNorm(torque, params_.max_torque)));
  // Fingers: the PR2's fingers are coupled, so the gripper closes symmetrically about the palm whatever it holds. The
  // left finger is the driven one: a velocity drive proportional to its error, up to the joint's speed, with the
  // effort limit (Bullet's servo mode asks for the whole error in one step and makes a squeezing finger chatter).
  // The right finger follows the left one's position with a stiff drive, which is the coupling.
  const FingerDescription& left = gripper_.fingers[0];
  const FingerDescription& right = gripper_.fingers[1];
  const double q_left = fingerPosition(0), q_right = fingerPosition(1);
  const double error = std::clamp(0.5 * finger_target_, left.lower, left.upper) - q_left;
  // Bullet's linear motor drives palm-relative-to-finger velocity: the finger's own rate enters negated.
  joints_[0]->setTargetVelocity(0, -std::clamp(params_.finger_gain * error, -left.velocity, left.velocity));
  joints_[0]->setMaxMotorForce(0, std::min(finger_effort_, left.effort));
  const double follow = std::clamp(q_left, right.lower, right.upper) - q_right;
  joints_[1]->setTargetVelocity(0,
                                -std::clamp(params_.coupling_gain * follow, -4 * right.velocity, 4 * right.velocity));
  joints_[1]->setMaxMotorForce(0, params_.coupling_force);
}

void Hand::postStep() {
  // Contacts: every manifold between a hand body and something else.
  tip_contacts_.clear();
  contact_force_ = 0;
  std::map<const btCollisionObject*, double> by_body;
  std::map<const btCollisionObject*, btVector3> point_of;
  // Per other body, its hardest contact point on the hand: the hand body and the point in its frame.
  std::map<const btCollisionObject*, std::tuple<double, const btCollisionObject*, btVector3>> hardest_on_hand;
  btDispatcher& dispatcher = *world_.getDispatcher();
  const btCollisionObject* tips[2] = {tips_[0].body.get(), tips_[1].body.get()};
  const btCollisionObject* palm = palm_.body.get();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const bool a_hand = a == palm || a == tips[0] || a == tips[1];
    const bool b_hand = b == palm || b == tips[0] || b == tips[1];
    if (a_hand == b_hand) continue;
    const btCollisionObject* hand = a_hand ? a : b;
    const btCollisionObject* other = a_hand ? b : a;
    for (int k = 0; k < manifold->getNumContacts(); ++k) {
      const btManifoldPoint& p = manifold->getContactPoint(k);
      const double force = p.getAppliedImpulse() / dt_;
      if (force <= 0) continue;
      contact_force_ += force;
      by_body[other] += force;
      point_of[other] = a_hand ? p.getPositionWorldOnA() : p.getPositionWorldOnB();
      auto& [hardest_force, on, local] = hardest_on_hand[other];
      if (force > hardest_force) {
        hardest_force = force;
        on = hand;
        local = a_hand ? p.m_localPointA : p.m_localPointB;
      }
      for (int f = 0; f < 2; ++f) {
        if (hand != tips[f]) continue;
        FingertipContact c;
        c.finger = f;
        c.point = fromBullet(a_hand ? p.m_localPointA : p.m_localPointB);
        // m_normalWorldOnB points from B towards A: outward of the fingertip when the fingertip is B.
        const btVector3 n_world = a_hand ? -p.m_normalWorldOnB : p.m_normalWorldOnB;
        c.normal = fromBullet(hand->getWorldTransform().getBasis().transpose() * n_world);
        c.force = force;
        c.body = nameOf(other);
        tip_contacts_.push_back(c);
      }
    }
  }

  // Fingers: stalled when short of the target and no longer moving. The closing speed is averaged over about
  // stall_time, because a squeezing finger chatters by a few mm/s about a standstill.
  const double alpha = std::min(1.0, dt_ / std::max(params_.stall_time, dt_));
  mean_speed_ += alpha * (fingerSpeed(0) - mean_speed_);
  // The driven (left) finger's joint force against its opening axis is the effort closing the gripper; it is
  // averaged like the speed.
  const Eigen::Vector3d axis = palmPose().linear() * gripper_.fingers[0].axis;
  mean_effort_ += alpha * (-axis.dot(fromBullet(feedback_[0].m_appliedForceBodyB)) - mean_effort_);
  stall_time_ = std::abs(mean_speed_) < params_.stall_speed ? stall_time_ + dt_ : 0;

  if (move_.state != MoveStatus::State::kMoving) return;
  elapsed_ += dt_;
  const btCollisionObject* hardest = nullptr;
  for (const auto& [body, force] : by_body) {
    if (!hardest || force > by_body[hardest]) hardest = body;
  }
  auto finish = [&](MoveStatus::State state) {
    move_.state = state;
    move_.contact_force = contact_force_;
    if (hardest) {
      move_.contact_body = nameOf(hardest);
      move_.contact_point = fromBullet(point_of[hardest]);
      const auto& [unused, on, local] = hardest_on_hand[hardest];
      move_.contact_hand_link = on == palm ? "palm" : on == tips[0] ? "left fingertip" : "right fingertip";
      move_.contact_point_in_link = fromBullet(local);
    }
  };
  if (stop_on_contact_ && contact_force_ > stop_force_) {
    finish(MoveStatus::State::kContact);
    holdHere();
    return;
  }
  const Eigen::Isometry3d x = palmPose();
  const Eigen::Isometry3d c = commanded();
  if ((c.translation() - x.translation()).norm() > params_.blocked_error) {
    finish(MoveStatus::State::kBlocked);
    holdHere();
    return;
  }
  if (elapsed_ < duration_) return;
  const double position_error = (goal_.translation() - x.translation()).norm();
  const double angle_error = Eigen::AngleAxisd(goal_.linear() * x.linear().transpose()).angle();
  if (position_error <= params_.reach_position && angle_error <= params_.reach_angle) {
    finish(MoveStatus::State::kReached);
    return;
  }
  unreached_time_ += dt_;
  if (unreached_time_ > params_.blocked_time) {
    finish(MoveStatus::State::kBlocked);
    holdHere();
  }
}

}  // namespace pr2_sim_bullet
