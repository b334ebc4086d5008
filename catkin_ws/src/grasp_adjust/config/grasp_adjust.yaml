# Defaults of the adjust_grasp nodelet (all also in dynamic_reconfigure, cfg/AdjustGrasp.cfg).
# Weights: the paper's [-0.01, -0.3, -0.1, 10, 1, 1, 1].
w_point_cost: -0.01
w_normals: -0.3
w_symmetry: -0.1
w_centroid_error: 10.0
w_collision_count: 1.0
w_translation_cost: 1.0
w_rotation_cost: 1.0
# Search: m = 5, c = 0.03 m, +-45 deg, n = 2, p = 5, 25 steps, t = 0.002 m, r = 0.05 rad.
grid_size: 5
grid_cell: 0.03
coarse_steps: 2
deep_candidates: 5
# Ours: the deep descent takes the best coarse result of every start yaw (0, +-45 deg) first, then the rest by cost,
# never two the coarse pass brought onto one pose; the p best by cost can all be one start yaw's (the upright tea box
# turned -16 deg: the five +45 deg starts ended on its corner, the -45 deg ones reach its face). false: the paper's.
deep_every_start_yaw: true
max_deep_steps: 25
translation_step: 0.002
rotation_step: 0.05
min_space_points: 15      # design notes: "at least 15 points in the space box for a good grasp"
max_collision_points: 0
# Ours: a global search with nothing viable runs once more on a grid centred on the object nearest the pivot (points
# within recentre_radius m of the nearest one); the paper's grid reaches only 6 cm, the basin target is 10 cm.
recentre: true
recentre_radius: 0.05
recentre_depth: 0.05      # m: points farther behind the pivot along the approach (the hand's own speckle) are not objects
recentre_height: 0.02     # m: points lower above the table (its stereo noise) are not objects
recentre_max_shift: 0.2   # m: no re-centring farther (another pregrasp's object; phantoms at the view's rim)
# Ours: a global start pose touching nothing slides forward along its approach (advance_step at a time, at most
# max_advance m) to the first pose that touches the cloud; the paper's grid lies across the approach only.
max_advance: 0.05
advance_step: 0.01
# Ours: ... and on until its target box holds a point, short of a collision (a start whose fingertips only reach a
# face lost its rank to turned starts with a corner in the target box).
advance_into_target: true
# Ours: up to face_yaws more start yaws, squared with the walls (near-horizontal normals, modulo 90 deg) the cloud
# shows within face_radius m of the pivot; the paper's starts lie 45 deg apart, and from 15-30 deg off a box's walls
# the descent ends on a corner as often as on a face. 0: the paper's start yaws only.
face_yaws: 2
face_radius: 0.1
# Ours: with a target region (the action's has_target_region), a grasp is viable only if at most this fraction of the
# points between its fingers lie outside the region: an object just before the aimed one (the tea box's soup can)
# was squeezed with the grasp point inside. 1: only the grasp point is bounded.
max_outside_region: 0.25
# Ours: rad (50 deg), the most a grasp's approach may turn from the intended one (the camera's view): a side grasp
# turned further approaches across the depth the camera did not see (the tea box with the soup can: every grasp
# turned 53-101 deg failed). Top grasps turn no approach. 3.1416: unbounded, the paper's search.
max_approach_turn: 0.8727
# Ours: when no descent ends viable, the lowest-cost viable pose the search scored on its way (a start, a slide step,
# a probe) is the result: collision is a soft cost term, and descents from viable starts can all end a few points
# inside an object (the tape roll grasped by its wall: 3 of 10 flat positions had no viable grasp). false: the paper's.
viable_fallback: true
# Cloud: 3 mm voxels, 5 mm table margin, clouds older than 2 s are stale.
voxel_size: 0.003
table_margin: 0.005
max_cloud_age: 2.0
tf_timeout: 0.2
max_markers: 5
# The hand's own palm and fingers (the model's boxes, grown by self_padding) are removed from the cloud: the gripper
# camera sees its open fingers. So are points seen through the palm and fingers as they really are (the model file's
# sight boxes): false matches of the fingertips, which lie nearer than the disparity range reaches. Empty self_frame
# disables the filter.
self_frame: ""                # the launch files of the gripper-camera pipelines set r_gripper_palm_link
self_padding: 0.01
# Normals only on the image rectangle holding the search region's points (the same normals there as on the whole
# image, which false computes).
crop_image: true
# Isolated points (fewer than outlier_min_neighbours others within outlier_radius m, after the voxel filter) are
# stereo noise, not objects: removed, so that an empty view is EMPTY_CLOUD. 0 disables.
outlier_min_neighbours: 3
outlier_radius: 0.01
