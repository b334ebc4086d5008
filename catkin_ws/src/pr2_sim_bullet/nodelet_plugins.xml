<library path="lib/libpr2_sim_bullet_nodelets">
  <class name="pr2_sim_bullet/camera_info_publisher" type="pr2_sim_bullet::CameraInfoPublisherNodelet" base_class_type="nodelet::Nodelet">
    <description>Calibration (CameraInfo) of the simulated WGE100 gripper stereo pair.</description>
  </class>
</library>
