<launch>
  <!-- The whole stack on a real PR2-style robot (no simulator), in ONE nodelet manager: the gripper stereo chain,
       grasp_adjust, the reactive grasp and the pick executive. Send pick_executive/Pickup goals to pickup or
       pick_executive/ClearTable goals to clear_table.
       What the robot must provide (names are arguments):
       - tf from world_frame (gravity-aligned, z up) to gripper_frame and to the camera's optical frames;
       - the raw gripper stereo pair and camera_info under camera/ (source:=driver, e.g. wge100_camera), or two UVC
         webcams (source:=v4l2) with calibration URLs;
       - a reactive_tactile/MoveGripper action (Cartesian guarded moves of gripper_frame) and a
         reactive_tactile/GripperCommand action (gap and effort) - on a PR2, thin adapters to the arm's Cartesian
         controller and to r_gripper_controller/gripper_action;
       - reactive_tactile/PressureState on pressure (on a PR2: /pressure/r_gripper_motor) and the finger joints on
         joint_states. -->
  <arg name="rviz" default="false" doc="also start rviz with grasp_rviz's robot.rviz and the grasp tester"/>
  <arg name="manager" default="pick_manager"/>
  <arg name="camera" default="gripper_stereo" doc="namespace of the gripper stereo pair's topics"/>
  <arg name="source" default="driver" doc="driver (the robot's camera driver publishes), v4l2 or replay"/>
  <arg name="projector_mode" default="2" doc="0 off, 1 on, 2 alternate"/>
  <arg name="projector_backend" default="service" doc="service, serial or none (free-running projector)"/>
  <arg name="projector_service" default="/set_projector_mode"/>
  <arg name="serial_device" default="/dev/ttyACM0"/>
  <arg name="left_device" default="/dev/video0"/>
  <arg name="right_device" default="/dev/video1"/>
  <arg name="left_camera_info_url" default=""/>
  <arg name="right_camera_info_url" default=""/>
  <arg name="camera_frame" default="r_gripper_stereo_left_optical_frame" doc="v4l2 / replay: the left optical frame"/>
  <arg name="stream" default="$(eval 'textured' if arg('projector_mode') != '0' else 'raw')"/>
  <arg name="world_frame" default="base_footprint" doc="gravity-aligned frame of the pregrasps and table height"/>
  <arg name="gripper_frame" default="r_gripper_palm_link" doc="frame G of the hand (Gx approach)"/>
  <arg name="table_height" default="0.75" doc="m, z of the table top in world_frame"/>
  <arg name="workspace_centre" default="[0.6, 0.0]" doc="x, y the fixed pregrasps look at, in world_frame"/>
  <arg name="bin_position" default="[0.6, -0.65, 0.63]" doc="clear_table releases objects here, in world_frame"/>
  <arg name="move_action" default="move_gripper"/>
  <arg name="gripper_action" default="gripper_command"/>
  <arg name="pressure" default="/pressure/r_gripper_motor"/>
  <arg name="joint_states" default="/joint_states"/>
  <arg name="head_cloud" default="/narrow_stereo/points2" doc="the head's cloud, for AUTO pregrasps (a PR2: narrow stereo)"/>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen">
    <param name="num_worker_threads" value="8"/>
  </node>
  <include file="$(find gripper_stereo_driver)/launch/gripper_stereo.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="start_manager" value="false"/>
    <arg name="camera" value="$(arg camera)"/>
    <arg name="source" value="$(arg source)"/>
    <arg name="projector_mode" value="$(arg projector_mode)"/>
    <arg name="projector_backend" value="$(arg projector_backend)"/>
    <arg name="projector_service" value="$(arg projector_service)"/>
    <arg name="serial_device" value="$(arg serial_device)"/>
    <arg name="stream" value="$(arg stream)"/>
    <arg name="crop_frame" value="$(arg gripper_frame)"/>
    <arg name="left_device" value="$(arg left_device)"/>
    <arg name="right_device" value="$(arg right_device)"/>
    <arg name="left_camera_info_url" value="$(arg left_camera_info_url)"/>
    <arg name="right_camera_info_url" value="$(arg right_camera_info_url)"/>
    <arg name="frame_id" value="$(arg camera_frame)"/>
  </include>
  <include file="$(find grasp_adjust)/launch/grasp_adjust.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="start_manager" value="false"/>
    <arg name="cloud" value="$(arg camera)/points2"/>
    <arg name="working_frame" value="$(arg world_frame)"/>
    <arg name="self_frame" value="$(arg gripper_frame)"/>
  </include>
  <include file="$(find reactive_tactile)/launch/reactive_grasp.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="start_manager" value="false"/>
    <arg name="pressure" value="$(arg pressure)"/>
    <arg name="move_action" value="$(arg move_action)"/>
    <arg name="gripper_action" value="$(arg gripper_action)"/>
    <arg name="joint_states" value="$(arg joint_states)"/>
    <arg name="world_frame" value="$(arg world_frame)"/>
    <arg name="gripper_frame" value="$(arg gripper_frame)"/>
  </include>
  <include file="$(find pick_executive)/launch/pick_executive.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="start_manager" value="false"/>
    <arg name="cloud" value="$(arg camera)/points2"/>
    <arg name="image" value="$(arg camera)/left/image_raw"/>
    <arg name="image_rect" value="$(eval arg('camera') + '/' + ('' if arg('stream') == 'raw' else arg('stream') + '/') + 'left/image_rect')"/>
    <arg name="disparity" value="$(eval arg('camera') + '/' + ('' if arg('stream') == 'raw' else arg('stream') + '/') + 'disparity')"/>
    <arg name="head_cloud" value="$(arg head_cloud)"/>
    <arg name="table_height" value="$(arg table_height)"/>
    <arg name="move_action" value="$(arg move_action)"/>
    <arg name="gripper_action" value="$(arg gripper_action)"/>
    <arg name="pressure" value="$(arg pressure)"/>
    <arg name="joint_states" value="$(arg joint_states)"/>
    <arg name="frame" value="$(arg world_frame)"/>
    <arg name="workspace_centre" value="$(arg workspace_centre)"/>
    <arg name="bin_position" value="$(arg bin_position)"/>
  </include>
  <include if="$(arg rviz)" file="$(find grasp_rviz)/launch/rviz.launch">
    <arg name="config" value="robot"/>
    <arg name="frame" value="$(arg world_frame)"/>
    <arg name="cloud" value="$(arg camera)/points2"/>
    <arg name="table_height" value="$(arg table_height)"/>
  </include>
</launch>
