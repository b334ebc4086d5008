<library path="lib/libgripper_stereo_driver_nodelets">
  <class name="gripper_stereo_driver/texture_classifier" type="gripper_stereo_driver::TextureClassifierNodelet" base_class_type="nodelet::Nodelet">
    <description>Tags frames as projector-lit or not from their texture energy (free-running projector).</description>
  </class>
</library>
