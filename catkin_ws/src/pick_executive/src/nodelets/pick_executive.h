/**
 * @file pick_executive.h
 * @brief ROS layer of the pick executive: the `pickup` action (pick_executive/Pickup) sequencing the simulator's
 * (or robot's) motion actions, the gripper stereo cloud, grasp_adjust and reactive_tactile.
 */
#pragma once

#include "pick_executive/ClearTableAction.h"
#include "pick_executive/PickupAction.h"
#include "pick_executive/pick_core.h"
#include "pick_executive/tabletop.h"

#include <actionlib/client/simple_action_client.h>
#include <actionlib/server/simple_action_server.h>
#include <grasp_adjust/AdjustGraspAction.h>
#include <grasp_adjust/cloud_fusion.h>
#include <grasp_adjust/gripper_model.h>
#include <reactive_tactile/GripperCommandAction.h>
#include <reactive_tactile/MoveGripperAction.h>
#include <reactive_tactile/PressureState.h>
#include <reactive_tactile/ReactiveGraspAction.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <array>
#include <atomic>
#include <cmath>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace pick_executive {

/**
 * @brief Serves `pickup` and `clear_table`: one goal at a time (a new goal on the same action preempts the running one
 * at its next wait).
 *
 * Interfaces (relative to the node's namespace):
 *  - action servers `pickup` (Pickup) and `clear_table` (ClearTable: pickups until the table is clear, each held
 *    object dropped into the bin at `~bin_position`); one goal of either runs at a time, the other waits;
 *  - action clients `move_gripper`, `gripper_command` (reactive_tactile), `adjust_grasp` (grasp_adjust),
 *    `reactive_grasp` (reactive_tactile), made on the first goal: actionlib's client constructor blocks until ROS
 *    time is valid, which in `onInit` would block a nodelet manager that has still to load the simulator;
 *  - `cloud` (sensor_msgs/PointCloud2), subscribed only while waiting for a fresh cloud (the stereo chain is lazy);
 *  - `joint_states` (finger gap = sum of `~finger_joints`) and `pressure` (reactive_tactile/PressureState).
 *
 * Every wait is bounded in wall time as well, so a simulator whose clock stops gives an error, not a hang.
 * Parameters: see config/pick_executive.yaml.
 */
class PickExecutive {
 public:
  PickExecutive(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~PickExecutive();

 private:
  using MoveClient = actionlib::SimpleActionClient<reactive_tactile::MoveGripperAction>;
  using GripperClient = actionlib::SimpleActionClient<reactive_tactile::GripperCommandAction>;
  using AdjustClient = actionlib::SimpleActionClient<grasp_adjust::AdjustGraspAction>;
  using ReactiveClient = actionlib::SimpleActionClient<reactive_tactile::ReactiveGraspAction>;

  /// Outcome of one step: code is a PickupResult error code (SUCCESS to go on).
  struct Status {
    int32_t code = PickupResult::SUCCESS;
    std::string message;
    bool ok() const { return code == PickupResult::SUCCESS; }
  };

  void execute(const PickupGoalConstPtr& goal);
  void executeClear(const ClearTableGoalConstPtr& goal);
  /// The clear_table loop; fills @p result except total_time.
  void clear(const ClearTableGoal& goal, ClearTableResult* result);
  /// Carries the held object from the hand's last pose over the bin, releases it, and rises back to carry height.
  Status dropIntoBin();
  /// After a failed pickup: opens the hand and rises straight up to carry height (out of the clutter).
  Status retreat();
  /// The way to @p pregrasp: up to carry height (force-limited: the hand may start touching something), over its
  /// entry point (the pregrasp backed off by ~approach_backoff along its Gx) and down to it (guarded). The caller then
  /// moves in to the pregrasp.
  Status approachPregrasp(const geometry_msgs::PoseStamped& pregrasp);
  /// The move from the pregrasp to a global search's new pregrasp: straight (the paper's), and when that stops on a
  /// contact (an object between the two; we have no motion planner), back to where it started and around, the way
  /// every pregrasp is reached (approachPregrasp), if ~detour_blocked.
  Status moveToNewPregrasp(const geometry_msgs::PoseStamped& pregrasp);
  /// The pregrasp a goal names (TOP, SIDE, GIVEN), or INVALID_GOAL.
  Status pregraspOf(const PickupGoal& goal, geometry_msgs::PoseStamped* pregrasp);
  /// pregraspOf's pose alone (fixed, given or AUTO), without the pickup's heading.
  Status pregraspPose(const PickupGoal& goal, geometry_msgs::PoseStamped* pregrasp);
  /// AUTO: the head cloud's tabletop clusters (nearest the workspace centre first) minus the given-up ones.
  Status autoPregrasp(geometry_msgs::PoseStamped* pregrasp);
  /// A fresh head cloud in frame_ without the hand's own points (@p cloud) and its tabletop clusters.
  Status headClusters(std::vector<TabletopCluster>* clusters, pcl::PointCloud<pcl::PointXYZ>* cloud);
  /// The goal's target (Pickup.action's target): for AIMED_OBJECT, target_region_ from the aimed-at head cluster;
  /// NOTHING_SEEN if the head sees none there.
  Status aimTarget(const PickupGoal& goal, const geometry_msgs::PoseStamped& pregrasp);
  /// @p pose in frame_ (tf's latest transform if its frame differs), or @p code with @p what in the message.
  Status inFrame(const geometry_msgs::PoseStamped& pose, int32_t code, const std::string& what,
                 Eigen::Isometry3d* out) const;
  /// target_region_ from a fresh head cloud's cluster nearest @p aim (x, y in frame_; aimedCluster), which goes to
  /// @p aimed if given.
  Status targetNear(const Eigen::Vector2d& aim, TabletopCluster* aimed = nullptr);
  /// squeezeAcross with the ~auto_squeeze_* rules (the opening plus the slack as the widest).
  bool squeezable(const TabletopCluster& c) const;
  /// Bounds this pickup's searches to squeeze @p c across @p axis (horizontal), the narrowest window first if its
  /// outline can be trusted with it (squeeze_first_).
  void squeezeAlong(const TabletopCluster& c, const Eigen::Vector3d& axis);
  /// target_region_: @p target's bounds grown by ~target_margin.
  Status targetCluster(const TabletopCluster& target);
  /// Waits (wall time, cloud_timeout) for a cloud on @p topic stamped after @p after; subscribed only meanwhile.
  /// The wall time the returned cloud arrived goes to cloud_arrival_; for the gripper's `cloud`, the arrivals of its
  /// stereo chain's stages (the same stamp) to stage_arrival_.
  Status waitCloud(const std::string& topic, const ros::Time& after, sensor_msgs::PointCloud2ConstPtr* cloud);
  /// A pickup: goal checks, then attempt() from the goal's pregrasp and, after a physical miss, up to ~regrasps more
  /// from the missed grasp's pregrasp (phases appended to @p result).
  Status run(const PickupGoal& goal, PickupResult* result);
  /// One pass of the pipeline from @p pregrasp: move there, sense, searches, grasp, lift by @p lift, verdict.
  Status attempt(const PickupGoal& goal, const geometry_msgs::PoseStamped& pregrasp, double lift, PickupResult* result);
  /// Multi-view SENSE: a fresh map around the pregrasp's target, the head cloud (~multi_view_head) and @p count
  /// gripper views on viewArc fused in it (a view whose move is blocked is skipped, the last is the pregrasp's own);
  /// @p fused is the map's cloud. Also takes the pad baselines (as sense()).
  Status lookAround(const geometry_msgs::PoseStamped& pregrasp, int count, sensor_msgs::PointCloud2ConstPtr* fused);
  /// Inserts @p cloud into fusion_ from its sensor origin (tf at its stamp), the hand's own points removed.
  Status addToMap(const sensor_msgs::PointCloud2ConstPtr& cloud, double max_range);
  /// The map's occupied voxel centres as a cloud in frame_, stamped @p stamp; NOTHING_SEEN if there are none.
  Status mapCloud(const ros::Time& stamp, sensor_msgs::PointCloud2ConstPtr* cloud) const;
  void startPhase(Phase phase);
  void endPhase(PickupResult* result);

  Status ensureClients(bool need_reactive);
  template <class Client>
  Status waitForServer(Client& client, const std::string& name, int32_t code);
  /// Waits for the client's goal to finish: PREEMPTED (after cancelling it) on a preempt request, @p timeout_code
  /// after @p wall_timeout s.
  template <class Client>
  Status waitDone(Client& client, const std::string& what, double wall_timeout, int32_t timeout_code);

  Status move(const geometry_msgs::PoseStamped& target, bool guarded, const std::string& what,
              reactive_tactile::MoveGripperResult* out);
  /// move(), and MOTION_BLOCKED (naming @p what and the outcome) unless it ended REACHED, or, @p loaded (an object
  /// in the hand), BLOCKED within ~loaded_tolerance of the target (arrivedLoaded).
  Status moveReached(const geometry_msgs::PoseStamped& target, bool guarded, const std::string& what,
                     bool loaded = false);
  /// True if a move with an object in the hand that ended BLOCKED at @p final stopped within ~loaded_tolerance
  /// (position, angle) of @p target.
  bool arrivedLoaded(const geometry_msgs::PoseStamped& final, const geometry_msgs::PoseStamped& target);
  Status commandGripper(double gap, double effort, reactive_tactile::GripperCommandResult* out);
  /// A cloud stamped after @p after; the pads' baseline is then due from samples after it (padBaselines).
  Status sense(const ros::Time& after, sensor_msgs::PointCloud2ConstPtr* cloud);
  /// Pad baselines from the samples since the last sense() (the hand has not moved since); TACTILE_FAILURE if too few
  /// arrive within ~state_timeout. Nothing to do without ~require_pads.
  Status padBaselines();
  Status adjust(uint8_t mode, const geometry_msgs::PoseStamped& intended, const sensor_msgs::PointCloud2ConstPtr& cloud,
                grasp_adjust::GraspCandidate* best);
  Status graspReactive(const grasp_adjust::GraspCandidate& grasp, geometry_msgs::PoseStamped* hand);
  Status graspPlain(const grasp_adjust::GraspCandidate& grasp, geometry_msgs::PoseStamped* hand);
  /// Is the object still held (gap and, with @p pads and ~require_pads, both pads, from samples after @p after)?
  /// DROPPED_AFTER_LIFT naming @p when if not.
  Status verdict(const ros::Time& after, const std::string& when, bool pads = true);
  /// Move without stopping on light contacts (force limit ~carry_force), at @p speed.
  Status carry(const geometry_msgs::PoseStamped& target, double speed, const std::string& what);

  void onJointStates(const sensor_msgs::JointStateConstPtr& msg);
  void onPressure(const reactive_tactile::PressureStateConstPtr& msg);
  bool preemptRequested() const;
  double openingFor(const grasp_adjust::GraspCandidate& grasp) const;

  ros::NodeHandle nh_, pnh_;
  // Parameters (config/pick_executive.yaml).
  Workspace workspace_;
  TabletopParams tabletop_;
  double auto_depth_ = 0.03;  ///< AUTO: grasp fingertips this far below the object's top (pregraspAbove)
  int auto_give_up_ = 2;      ///< AUTO in clear_table: an object failed this often is skipped
  /// AUTO: m of clearance around the hand's palm and fingers on the way down to the pregrasp (clearPregraspAbove) ...
  double auto_clearance_ = 0.01;
  /// ... and head-cloud points tolerated in the way (stereo outliers) before the pregrasp is turned.
  int auto_clearance_points_ = 5;
  /// AUTO targets of this clear_table run and how often a pickup at each failed.
  std::vector<std::pair<Eigen::Vector3d, int>> auto_failures_;
  bool have_auto_target_ = false;
  Eigen::Vector3d auto_target_ = Eigen::Vector3d::Zero();
  /// AUTO: a cluster at least this many times longer than wide must be squeezed across its narrow side: the
  /// searches of its pickup keep Gy within ~auto_squeeze_max_angle of the AUTO pregrasp's (squeezeYawWindow) ...
  double auto_squeeze_elongation_ = 1.5;
  /// ... and so must one that fills at least this much of its rectangle (TabletopCluster::fill), a box: across a
  /// corner the pads meet two faces at 45 deg, beyond their friction cone, and push it away. Boxes seen by the head
  /// filled 88-96 %, a standing cylinder fills pi/4 = 79 % ...
  double auto_squeeze_fill_ = 0.86;
  /// ... m by which the head cluster's narrow side may exceed the opening and still be squeezed: the head's stereo
  /// widens an object by 3-9 mm a side (a lying 8.5 cm spam can measured 8.8-9.7 cm).
  double auto_squeeze_width_slack_ = 0.015;
  /// ... rad; 30 deg, about the friction cone of the pads on the household objects (friction 0.6: atan 0.6 = 31 deg).
  double auto_squeeze_max_angle_ = M_PI / 6;
  /// ... rad, but within this first (10 deg; see squeeze_first_), and only when nothing viable lies there within
  /// max_angle. Ours: on the generated piles boxes and lying cylinders were held by 17 of 17 grasps within 10 deg of
  /// their narrow axis, by 9 of 26 at 10-30 deg (ground truth poses; 2026-12-17..22 runs).
  double auto_squeeze_first_angle_ = 10.0 * M_PI / 180;
  bool have_squeeze_axis_ = false;  ///< this pickup's searches are bounded to squeeze along squeeze_axis_ ...
  /// ... and look within auto_squeeze_first_angle_ first: the outline fills at least auto_squeeze_fill_ of its
  /// rectangle, so its axis is the object's (a ragged one can be far off: the lying tea box seen 58 % filled came
  /// out 30 deg off its narrow axis, and the 10 deg window kept the grasps there).
  bool squeeze_first_ = false;
  /// The squeeze window (index into adjust()'s windows, narrowest first) the last global search found its grasp in:
  /// the local search after it starts there. A narrower window the first look had nothing viable in is not searched
  /// again on the closer one: a second search there would add to the frame-to-grasp time.
  size_t squeeze_stage_ = 0;
  /// Ours: an AIMED_OBJECT TOP pickup squeezes its object by the same rules, across the narrow axis of the head's
  /// outline (TabletopCluster::minor_axis). Without it the tea box lying 4-5 cm off the top pregrasp was grasped at an
  /// end, the fingers closing 63-72 deg off its narrow axis astride a corner, and closed on nothing (3 of 100 top
  /// trials, 2026-12-22, each twice with the regrasp).
  bool top_squeeze_ = true;
  /// Ours: the same for an AIMED_OBJECT SIDE pickup: behind the soup can the tea box was grasped turned 44-50 deg the
  /// other way, closing 55-75 deg off its narrow axis (side trials 93/100 without, 97/100 with it, 2026-12-22).
  bool side_squeeze_ = true;
  /// Ours: rad, the most a side pickup's grasp may turn (about the vertical) from its pregrasp's heading, over all
  /// its searches: each search turns its own start by up to 45 deg and more, and the local search starts from the
  /// global one's turn. A hand turned further comes at the object across depth neither look saw (measured on the
  /// tea box with the soup can before it, grasp_adjust's own 50 deg bound per search in place: 10 obstacle trials of
  /// 30 ended on grasps turned 59-90 deg in all, every one closed on a corner or on nothing). pi: unbounded.
  double side_max_turn_ = 50.0 * M_PI / 180.0;
  double pickup_heading_ = std::numeric_limits<double>::quiet_NaN();  ///< rad, the side pregrasp's; NaN: a top one
  Eigen::Vector3d squeeze_axis_ = Eigen::Vector3d::UnitY();
  TabletopCluster auto_cluster_;  ///< the cluster the last AUTO pregrasp aimed at
  /// AIMED_OBJECT pickups (ours): the aimed-at cluster's bounds grown by this bound the searches' grasp point (the
  /// head cloud's cluster tolerance: what lies farther off is another object) ...
  double target_margin_ = 0.015;
  /// ... and a cluster whose bounds lie farther than this from the aim (horizontal) is not the aimed one.
  double target_max_offset_ = 0.2;
  bool have_target_ = false;  ///< this pickup's searches keep the grasp point in target_region_ (frame_)
  Eigen::AlignedBox3d target_region_;
  // Multi-view (config/pick_executive.yaml).
  double view_arc_ = 0.6;            ///< rad swept by the views (viewArc)
  bool view_head_ = true;            ///< the head cloud goes into the map first
  double view_resolution_ = 0.005;   ///< m, map voxels
  double view_gripper_range_ = 0.6;  ///< m, gripper camera's useful range (30 mm baseline)
  double view_head_range_ = 1.5;     ///< m, head camera's
  double view_half_size_ = 0.3;      ///< m, the map spans the target +- this in x and y
  double view_height_ = 0.45;        ///< m, ... and from the table up to this above it
  std::string hand_frame_;           ///< frame of G, for removing the hand's own points from every view
  double hand_padding_ = 0.01;       ///< m around the hand model's boxes
  grasp_adjust::GripperModel hand_model_;
  std::unique_ptr<grasp_adjust::CloudFusion> fusion_;  ///< the running pickup's map (multi-view only)
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::string frame_;
  HoldParams hold_;
  double backoff_ = 0.1, max_lift_ = 0.3, move_speed_ = 0.1, max_contact_force_ = 20.0, max_gap_ = 0.09;
  double opening_margin_ = 0.0, min_opening_ = 0.02;
  double server_timeout_ = 30.0, move_timeout_ = 60.0, gripper_timeout_ = 30.0, cloud_timeout_ = 20.0;
  double adjust_timeout_ = 20.0, grasp_timeout_ = 120.0, state_timeout_ = 10.0;
  int pad_margin_ = 225, baseline_samples_ = 10;
  // clear_table (config/pick_executive.yaml).
  Eigen::Vector3d bin_position_{0.6, -0.65, 0.8};
  double bin_spread_ = 0.09;  ///< m between the release points of a 3 x 3 grid centred on bin_position_ (ours)
  int bin_drops_ = 0;         ///< objects released into the bin since start: the next release point
  double carry_height_ = 1.25, transfer_speed_ = 0.1, clear_lift_ = 0.1, approach_backoff_ = 0.2;
  double carry_force_ = 60.0;
  double hold_force_ = 50.0;  ///< N of the squeeze from the grasp to the release (reactive_tactile's firm close effort)
  double loaded_position_tolerance_ = 0.03, loaded_angle_tolerance_ = 0.1;
  int max_consecutive_failures_ = 2, max_attempts_ = 20;
  int regrasps_ = 1;            ///< new looks and grasps of one pickup after a physical miss (ours; the paper: 0)
  bool detour_blocked_ = true;  ///< moveToNewPregrasp goes around what stopped the straight move (ours)
  int local_replans_ = 1;       ///< GLOBAL_SEARCH re-plans on the closer look when LOCAL_SEARCH finds nothing (ours)
  std::vector<std::string> finger_joints_;

  std::unique_ptr<MoveClient> move_client_;
  std::unique_ptr<GripperClient> gripper_client_;
  std::unique_ptr<AdjustClient> adjust_client_;
  std::unique_ptr<ReactiveClient> reactive_client_;

  ros::Subscriber joint_sub_, pressure_sub_;
  mutable std::mutex mutex_;  // guards the latest messages below
  double latest_gap_ = 0.0;
  ros::Time latest_gap_stamp_;
  std::deque<reactive_tactile::PressureStateConstPtr> pressure_;  // recent samples, oldest first
  std::vector<int16_t> l_baseline_, r_baseline_;

  std::mutex run_mutex_;                  // one goal (pickup or clear_table) moves the hand at a time
  std::atomic<bool> clearing_{false};     // a clear_table goal is running: feedback and preempts are its
  geometry_msgs::PoseStamped last_pose_;  // palm pose of the last move or grasp result (empty frame: unknown)
  ros::Time baseline_after_;              // the last sense()'s move end: pad baseline samples come after it
  ros::WallTime cloud_arrival_;           // when waitCloud's last cloud arrived (for the cloud-to-grasp latency)
  /// The stereo chain's stages of that cloud (the same stamp): when its camera frame (on `image`), its rectified
  /// left image (`image_rect`) and its disparity (`disparity`) arrived; zero where one was not seen.
  enum Stage { kFrame = 0, kRectified, kDisparity, kStages };
  std::array<ros::WallTime, kStages> stage_arrival_;
  sensor_msgs::PointCloud2ConstPtr topic_cloud_;  // waitCloud's last cloud: a goal names it by stamp (zero-copy)
  bool share_clouds_ = true;   // adjust_grasp finds our clouds by stamp (false once it did not: another input topic)
  ros::WallTime adjust_sent_;  // when adjust() sent its last goal, and that goal's result's search and
  double adjust_search_ = 0;   // preparation times (s): the parts of the cloud-to-grasp latency
  double adjust_prepare_ = 0;
  ClearTableFeedback clear_feedback_;
  Phase phase_ = Phase::kMoveToPregrasp;
  ros::Time phase_start_;
  std::unique_ptr<actionlib::SimpleActionServer<PickupAction>> server_;
  std::unique_ptr<actionlib::SimpleActionServer<ClearTableAction>> clear_server_;
};

}  // namespace pick_executive
