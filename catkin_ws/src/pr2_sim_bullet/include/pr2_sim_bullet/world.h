/**
 * @file world.h
 * @brief Bullet physics of a scene: a static table and rigid objects, stepped at a fixed rate, headless.
 */
#pragma once

#include "pr2_sim_bullet/scene.h"
#include "pr2_sim_bullet/urdf_loader.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pr2_sim_bullet {

/// Physics settings; documented defaults.
struct WorldParams {
  double time_step = 1.0 / 240.0;  ///< s, fixed (determinism: same scene and steps give the same state)
  int solver_iterations = 20;      ///< Bullet sequential-impulse iterations per step
  /// Tangent directions of friction per contact point: 2 (SOLVER_USE_2_FRICTION_DIRECTIONS) or Bullet's default 1,
  /// which resists sliding only along the current slip direction (README, "Physics": held cylinders rolled out)
  int friction_directions = 2;
  double gravity = 9.81;          ///< m/s^2 along -z
  double table_thickness = 0.05;  ///< m
  /// m; deeper overlaps at load time are an error in the scene (a settled pile rests with up to about 1.5 mm)
  double max_start_penetration = 0.002;
};

/// One drawable primitive in the world frame.
struct VisualPart {
  ShapeType shape = ShapeType::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< as ObjectDescription::size
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d colour = Eigen::Vector3d(0.7, 0.7, 0.7);
  /// Seed of the surface texture (a fixed pattern on the object, moving with it); 0 draws the plain colour.
  uint32_t texture_seed = 1;
  std::shared_ptr<const TriangleMesh> mesh;  ///< kMesh: the triangles (drawn scaled by size, normally 1)
};

/// The hand on a compliant arm: the palm is pulled to its commanded pose by a force- and torque-limited spring,
/// so it tracks free motion closely, yields when it pushes on something, and can push a light object over.
struct HandParams {
  double arm_mass = 3.0;          ///< kg, effective mass of arm and hand at the palm (gravity is compensated)
  double arm_inertia = 0.05;      ///< kg m^2, effective rotational inertia about each axis
  double stiffness = 1500.0;      ///< N/m of the Cartesian spring
  double damping = 130.0;         ///< N s/m (about critical for arm_mass)
  double rot_stiffness = 40.0;    ///< N m/rad
  double rot_damping = 2.5;       ///< N m s/rad
  double max_force = 40.0;        ///< N the arm can exert (a PR2 arm pushes a few kg); beyond it the hand yields
  double max_torque = 4.0;        ///< N m
  double angular_speed = 1.0;     ///< rad/s of the commanded orientation during a move
  double stop_force = 3.0;        ///< N of total contact force on the hand that stops a guarded move
  double reach_position = 0.002;  ///< m: a move has reached its goal within this distance ...
  double reach_angle = 0.02;      ///< rad ... and this angle
  double blocked_error = 0.03;    ///< m the palm may lag its commanded pose before the move counts as blocked
  double blocked_time = 1.0;      ///< s the goal may stay unreached after the commanded motion ends
  double finger_friction = 1.0;   ///< Coulomb coefficient of the fingertip pads (rubber-like)
  double palm_friction = 0.5;
  double finger_inertia = 0.002;        ///< kg m^2 of each fingertip body about each axis
  double pad_stiffness = 30000.0;       ///< N/m of the rubber pads' contact (50 N squeeze: under 2 mm of compression)
  double pad_damping = 200.0;           ///< N s/m of the pads' contact
  double pad_spinning_friction = 0.01;  ///< m: torsional friction of the soft pads (torque = this * normal force)
  bool friction_anchors = true;         ///< keep the pads' contact points while they stick (Bullet friction anchors)
  double finger_gain = 10.0;            ///< 1/s: finger speed = gain * position error, up to the joint's velocity limit
  double coupling_gain = 40.0;          ///< 1/s: the right finger follows the left one's position at this rate ...
  double coupling_force = 300.0;  ///< N ... with this force: the coupling of the real fingers, stiff against side loads
  double stall_speed = 0.005;     ///< m/s: a gripper short of its target is stalled when its mean speed over ...
  double stall_time = 0.1;        ///< s ... this long stays below stall_speed for as long again
  double finger_tolerance = 0.001;  ///< m: a gripper command has reached its goal within this gap error
};

/// State of the last move of the hand.
struct MoveStatus {
  enum class State { kIdle, kMoving, kReached, kContact, kBlocked };
  State state = State::kIdle;
  std::string contact_body;                                 ///< the body pushing hardest on the hand at the end
  Eigen::Vector3d contact_point = Eigen::Vector3d::Zero();  ///< world frame
  double contact_force = 0;                                 ///< N, total on the hand at the end
  /// Where that body pushes hardest: "palm", "left fingertip" or "right fingertip" (empty without a contact), and
  /// the point in that link's frame, m (says which face of which link an unsensed stop came from).
  std::string contact_hand_link;
  Eigen::Vector3d contact_point_in_link = Eigen::Vector3d::Zero();
};

/// State of the fingers.
struct FingerStatus {
  double gap = 0;        ///< m between the pads
  double target = 0;     ///< m, the commanded gap
  double effort = 0;     ///< N, force of the finger drive (closing positive), averaged over stall_time
  bool stalled = false;  ///< short of the target and not moving (e.g. holding an object)
  bool reached = false;  ///< within finger_tolerance of the target
};

/// One contact on a fingertip, in the fingertip link's frame (reactive_tactile's FingertipLayout frame).
struct FingertipContact {
  int finger = 0;                                    ///< 0 left, 1 right
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< m, on the fingertip surface
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< outward normal of the fingertip there
  double force = 0;                                  ///< N, normal force
  std::string body;                                  ///< what it touches
};

/// Where an object is, for evaluation (ground truth, never given to the stack).
enum class ObjectLocation {
  kOnTable,    ///< its centre over the table, less than kOnTableHeight above it, not touching the fingertips
  kInBin,      ///< its centre inside the bin
  kElsewhere,  ///< in the hand, on the floor, or in the air
};

/// m above the table top an object's centre may be and still count as on the table (a 30 cm bottle standing).
constexpr double kOnTableHeight = 0.3;

/**
 * @brief The simulated world. load() builds a new Bullet world from a scene and swaps it in only if it is valid,
 * so a bad scene leaves the running one untouched.
 */
class World {
 public:
  /// Throws std::invalid_argument naming the first parameter that is not positive and finite.
  explicit World(const WorldParams& params = WorldParams(), const HandParams& hand = HandParams());
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Replaces the scene. Throws SceneError (naming the file and the objects) if objects interpenetrate at start;
  /// then the previous scene keeps running. Runs the scene's settle_time afterwards.
  void load(const SceneDescription& scene);
  /// Advances @p steps fixed time steps.
  void step(int steps = 1);
  /// Simulated time since load(), s.
  double time() const;

  const SceneDescription& scene() const;
  std::vector<std::string> objectNames() const;
  /// world_from_object of a named object; throws std::out_of_range for an unknown name.
  Eigen::Isometry3d objectPose(const std::string& name) const;
  Eigen::Vector3d objectLinearVelocity(const std::string& name) const;
  /// Where the named object is now; throws std::out_of_range for an unknown name.
  ObjectLocation objectLocation(const std::string& name) const;
  /// Everything to draw: the table, the objects and the hand's links, at their current poses.
  std::vector<VisualPart> visuals() const;
  /// First hit of the segment @p from -> @p to with any body; false when it hits nothing. For tests that check
  /// rendered depth (the frame path never ray-casts).
  bool rayCast(const Eigen::Vector3d& from, const Eigen::Vector3d& to, Eigen::Vector3d& hit) const;
  const WorldParams& params() const { return params_; }

  /// @name The hand
  /// The gripper appears in every scene loaded after setGripper(), open, at @p home (world_from_palm, frame G);
  /// loading a scene puts it back there. Without a gripper the hand calls below throw std::logic_error.
  /// @{
  void setGripper(const GripperDescription& gripper, const Eigen::Isometry3d& home);
  bool hasGripper() const;
  const GripperDescription& gripper() const;
  /// Starts a straight-line move of the palm to @p target at @p speed (m/s; the orientation turns at
  /// HandParams::angular_speed). With @p stop_on_contact the hand stops where the contact force first exceeds
  /// HandParams::stop_force. Replaces a move in progress. Throws std::invalid_argument for a non-finite pose, a
  /// rotation that is not orthonormal, or a speed that is not positive.
  /// @p stop_force (N) replaces HandParams::stop_force for this move when positive.
  void startMove(const Eigen::Isometry3d& target, double speed, bool stop_on_contact, double stop_force = 0.0);
  /// Holds the palm where it is now (ends a move as kIdle).
  void stopMove();
  const MoveStatus& moveStatus() const;
  /// Drives the fingers towards @p gap (m, clamped to the joint limits) with at most @p max_effort N of squeeze;
  /// the fingers stay symmetric about the palm (coupled, as on the PR2).
  void commandFingers(double gap, double max_effort);
  FingerStatus fingerStatus() const;
  /// Puts the hand at @p pose with the fingers at @p gap at once, at rest (for resets and tests).
  void teleportHand(const Eigen::Isometry3d& pose, double gap);
  Eigen::Isometry3d palmPose() const;
  /// world_from_fingertip of finger 0 (left) or 1 (right).
  Eigen::Isometry3d fingertipPose(int finger) const;
  /// world_from_frame of a sensor frame of the gripper (GripperDescription::frames); std::out_of_range if unknown.
  Eigen::Isometry3d gripperFramePose(const std::string& frame) const;
  /// Joint value of finger 0 or 1 (its pad's distance from the palm's centre plane), m.
  double fingerPosition(int finger) const;
  /// Contacts on the fingertips after the last step.
  std::vector<FingertipContact> fingertipContacts() const;
  /// Total contact force on palm and fingers after the last step, N.
  double handContactForce() const;
  const HandParams& handParams() const { return hand_params_; }
  /// @}

 private:
  struct Impl;
  WorldParams params_;
  HandParams hand_params_;
  std::shared_ptr<const GripperDescription> gripper_;
  Eigen::Isometry3d gripper_home_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<Impl> impl_;
};

}  // namespace pr2_sim_bullet
