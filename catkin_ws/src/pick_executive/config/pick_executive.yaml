# Parameters of the pick_executive nodelet (private namespace). Distances in m, forces in N, timeouts in s of wall
# time (every wait is also bounded by the wall clock, whatever /clock does).

# --- Workspace (pregrasps) ---
frame: base_footprint            # gravity-aligned frame (z up) of the pregrasps and of table_height
table_height: 0.75               # z of the table top (pr2_sim_bullet's scenes; set it from the scene or perception)
workspace_centre: [0.6, 0.0]     # x, y the fixed pregrasps look at (the simulator's table centre)
robot_position: [0.0, 0.0]       # x, y the side pregrasp approaches from
fingertip_offset: 0.186          # G to the fingertip front along Gx (pr2_sim_bullet's URDF)
top_clearance: 0.18              # fingertips above the table at the top pregrasp (paper)
side_clearance: 0.06             # fingertips above the table at the side pregrasp (paper)
side_standoff: 0.15              # fingertips this far before the workspace centre at the side pregrasp (ours)
side_max_turn: 0.8727            # rad (50 deg), the most a side pickup's grasp may turn from its pregrasp's heading over all its
                                 # searches (ours: turned further, the hand came at the tea box across depth no look
                                 # saw and closed on a corner or on nothing; 3.1416: unbounded)
top_squeeze: true                # an AIMED_OBJECT TOP pickup squeezes a box or elongated object across the narrow
                                 # axis of the head's outline, by the ~auto_squeeze_* rules (ours: the lying tea box
                                 # was grasped astride a corner, closing 63-72 deg off that axis)
side_squeeze: true               # the same for an AIMED_OBJECT SIDE pickup (ours: behind the soup can the tea box was
                                 # grasped turned 44-50 deg the other way, closing on a corner or on nothing)
backoff: 0.10                    # pregrasp = grasp backed off along Gx (design notes section 2)

# --- Motion and grasp ---
carry_height: 1.25               # z of the palm (frame G) for moves over the objects: to every pregrasp, to and from
                                 # the bin (fingertips ~6 cm above a 25 cm object)
approach_backoff: 0.2            # the way to a pregrasp: at carry height over the pregrasp backed off this far along its
                                 # Gx, down there, then in (above a top pregrasp; the robot's side of a side one)
move_speed: 0.1                  # m/s of free moves
max_contact_force: 20.0          # N, reactive grasp force limit, plain close effort, lift force limit
hold_force: 50.0                 # N, squeeze from the end of the grasp until the release (reactive_tactile's firm
                                 # close effort; the grasp itself closes at max_contact_force)
max_gap: 0.09                    # widest opening
min_opening: 0.02                # narrowest approach opening sent to the grasp
opening_margin: 0.0              # added to grasp_adjust's suggested opening (which already has its own margin)
max_lift: 0.3                    # largest lift_height accepted
regrasps: 1                      # after a physical miss (the grasp closed on nothing, or the object slipped out on
                                 # the lift) look and grasp again, this many times, from the missed grasp's pregrasp
                                 # (0-3; ours: the paper's pickup has one try; results count the GRASP phases)
detour_blocked: true             # the straight move to a global search's new pregrasp stopped by a contact: back to
                                 # where it started, up, and down to the new pregrasp from its entry point (ours: the
                                 # paper moves straight; we have no motion planner)
local_replans: 1                 # LOCAL_SEARCH finding no viable grasp on the closer look (use_global goals): a
                                 # GLOBAL_SEARCH on that look, the move to its pregrasp and one more look and local
                                 # search, this many times (0-3; ours: the paper's pickup fails there)

# --- AIMED_OBJECT target (Pickup.action's target; README "Aimed target") ---
target_margin: 0.015             # the aimed-at head cluster's bounds grown by this bound the grasp point (0-0.1)
target_max_offset: 0.2           # a cluster farther than this from the aim (horizontal) is not the aimed one (> 0)

# --- Verdict ---
finger_joints: [r_gripper_l_finger_joint, r_gripper_r_finger_joint]  # gap = sum of these joint_states positions
empty_gap: 0.0                   # gap of the closed, empty gripper
min_object_gap: 0.002            # above empty_gap counts as holding something (reactive_tactile's value)
require_pads: true               # also require both pads (cells 7-21) above their free-hand baseline
pad_margin: 225                  # counts above baseline (reactive_tactile's pad margin)
baseline_samples: 10             # pressure samples after each pregrasp move for the baseline (max per cell)

# --- Timeouts (wall s) ---
server_timeout: 30.0
move_timeout: 60.0
gripper_timeout: 30.0
cloud_timeout: 20.0              # for a cloud stamped after the last move
adjust_timeout: 20.0
grasp_timeout: 120.0             # the whole reactive grasp
state_timeout: 10.0              # joint_states / pressure after the lift, pressure baseline

# --- clear_table ---
bin_position: [0.6, -0.65, 0.63] # where the held object (the point between the fingertips) is released: over the
                                 # simulator's default bin (centre [0.6, -0.65], 36 cm across, rim at 0.55 m), 8 cm
                                 # above its rim, so a side grasp's palm stays over the rim and a top-grasped object
                                 # hangs into the bin; the way down ends where the bin's floor or its pile stops it.
                                 # (released 25 cm above the rim, 0-5 objects a run ended beside the bin)
bin_spread: 0.09                 # m: successive releases cycle over a 3 x 3 grid this far apart, centred on
                                 # bin_position, corners first (ours). Released over one point, upright objects landed
                                 # standing on each other and the tower's top left the bin (paper clutter side_03: 4 of
                                 # 6 runs). 0.09 keeps a 16 cm object's drop inside the 36 cm bin
transfer_speed: 0.1              # m/s of the carrying moves (unguarded)
carry_force: 60.0                # N, force limit of the carrying moves: a 0.37 kg can swinging in the hand pulls it
                                 # beyond the grasp's 20 N and the move would end BLOCKED; only a collision stops it
loaded_position_tolerance: 0.03  # m: a move with an object in the hand (lift, carry) that ends BLOCKED this close to
loaded_angle_tolerance: 0.1      # rad and this, of its target arrived: the object's weight sags the compliant arm
                                 # past the simulator's 2 mm / 0.02 rad reach tolerance (a 1 kg object: 7 mm)
clear_lift: 0.1                  # lift_height of each pickup when the clear_table goal gives 0
max_consecutive_failures: 2      # failed pickups in a row that end clear_table (goal's 0)
max_attempts: 20                 # pickups at most (goal's 0)

# --- Multi-view (Pickup/ClearTable goal views > 1; issue 8) ---
multi_view_arc: 0.6              # rad swept by the gripper views about the target (+-17 deg): top pregrasps swing
                                 # towards and away from the robot, side ones left and right (pick_core viewArc)
multi_view_head: true            # the head cloud goes into the map first (its view of the table and fronts)
multi_view_resolution: 0.005     # m, voxels of the map (the fusion's 5 mm default)
multi_view_gripper_range: 0.6    # m, gripper camera returns beyond this only clear their ray (30 mm baseline)
multi_view_head_range: 1.5       # m, head camera's (9 cm baseline; the table is 0.9-1.3 m away)
multi_view_half_size: 0.3        # m, the map spans the target +- this in x and y ...
multi_view_height: 0.45          # m, ... and from 2 cm under the table to this above it
hand_frame: r_gripper_palm_link  # frame G: the hand's own points (hand_model's boxes) are removed from every view
hand_padding: 0.01               # m around the hand model's boxes (grasp_adjust's self_padding)
