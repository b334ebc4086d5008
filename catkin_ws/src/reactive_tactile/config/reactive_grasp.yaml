# Parameters of the reactive_grasp nodelet (private namespace). Defaults are the original's (PR2 software of 2010,
# design notes section 4) unless marked "ours"; the state machine's ReactiveParams (reactive_grasp.h) documents each.
# Checked at start (ReactiveParams::validate): with an invalid set every goal is rejected with INVALID_GOAL naming it.

# --- Backend (ActionHandMotion) ---
move_action: move_gripper          # reactive_tactile/MoveGripper action
gripper_action: gripper_command    # reactive_tactile/GripperCommand action
joint_states: joint_states         # finger joints; the gap is their sum
finger_joints: [r_gripper_l_finger_joint, r_gripper_r_finger_joint]
world_frame: world                 # frame of every commanded and reported pose
gripper_frame: r_gripper_palm_link # frame G
server_timeout: 30.0               # s (wall) to wait for an action server
move_timeout: 60.0                 # s (wall) per move before it is cancelled (MOTION_FAILED)
gripper_timeout: 30.0              # s (wall) per gripper command
state_timeout: 1.0                 # s (wall): joint_states older than this are not trusted
pressure_wall_timeout: 5.0         # s (wall): longest wait for a pressure sample whatever /clock does (ours)

# --- Goal defaults ---
default_approach_distance: 0.1     # m, used when a goal's approach_distance is 0 (gripper_opening 0 means max_gap)

# --- Approach (4.1) ---
approach_step: 0.005               # m per guarded step; contacts are checked after each
approach_speed: 0.05               # m/s of guarded moves (ours)
move_speed: 0.1                    # m/s of free moves (ours)
back_off: 0.03                     # m back along the approach after a single-finger contact
side_step: 0.015                   # m sideways towards the touching finger
max_approach_tries: 5
side_step_shrink: 0.5              # side step factor once both fingers have touched
widen_on_contact: true             # ours: a fingertip contact with the fingers part open first opens them fully
goal_tolerance: 0.01               # m: a stop this close to the goal counts as arrived
max_approach_angle: 1.0471975511965976  # rad between the approach and Gx (ours)

# --- Compliant close (4.2) ---
close_step: 0.001                  # m of gap per step
close_step_period: 0.05            # s of sample time per step
close_effort: 50.0                 # N while closing (clamped to the goal's max_contact_force)
max_close_stall_steps: 3           # steps without progress that end the close (ours)

# --- Adjust (4.3) and firm close ---
adjust_forward: 0.02               # m along Gx when the deepest pad contact is too near the tip
adjust_shift: 0.007                # m along Gz when only one outer pad column touches (ours; original 0.015)
adjust_shift_shrink: 0.5           # shift factor when the contact flips sides (ours; 1 = the original)
max_adjust_tries: 3
min_contact_row: 1                 # the deepest pad contact must reach this row (0 tip .. 4 palm)
firm_close_effort: 50.0            # N (clamped to the goal's max_contact_force)
firm_close_settle: 0.25            # s of sample time after the firm close (ours)
side_grasp_forward: 0.06           # m the goal moves for the retry of a side grasp
top_grasp_forward: 0.03            # m ... of a top grasp
grasp_tries: 2

# --- Verdict ---
empty_gap: 0.0                     # m, gap of the closed, empty gripper
min_object_gap: 0.002              # m above empty_gap that counts as holding something
max_gap: 0.09                      # m, widest opening

# --- Sensor health and contact detection ---
sample_timeout: 0.5                # s (ROS time) without a pressure sample: NO_ / STALE_PRESSURE_DATA (ours)
contact:
  short_reset_samples: 10          # baseline = max of this many samples (before each grasp)
  full_reset_samples: 50           # ... (after each open)
  zero_sample_period: 0.05         # s between them
  edge_margin: 125                 # counts above baseline, cells 0-6
  pad_margin: 225                  # counts above baseline, pad cells 7-21
  drift_rate: 20.0                 # counts/s an untouched baseline follows a rising reading (ours)
  debounce: 1
  release: 2
