# The paper's figure 2: a detergent bottle at the workspace centre whose lower part protrudes behind its body, out
# of the head camera's sight (objects/detergent_bottle.urdf). A top grasp planned on the head's view closes across
# the body's 5 cm depth and puts the far finger into the protrusion; the gripper camera, looking down from the
# pregrasp, sees it (pick_executive's sim_scenarios test: head-only plan versus the multi-view fused map).
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
settle_time: 0.5
objects:
  - name: detergent_bottle
    shape: urdf
    file: objects/detergent_bottle.urdf
    pose: {xyz: [0.6, 0.0, 0.81], rpy: [0, 0, 0]}  # the body's centre, 6 cm above the table
