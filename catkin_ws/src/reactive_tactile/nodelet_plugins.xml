<library path="lib/libreactive_tactile_nodelets">
  <class name="reactive_tactile/pressure_markers" type="reactive_tactile::PressureMarkersNodelet" base_class_type="nodelet::Nodelet">
    <description>Fingertip cells drawn at their places, coloured by pressure (MarkerArray).</description>
  </class>
  <class name="reactive_tactile/reactive_grasp" type="reactive_tactile::ReactiveGraspNodelet" base_class_type="nodelet::Nodelet">
    <description>Contact-reactive grasp (Hsiao et al. 2010): the reactive_grasp action and the compliant_close and adjust_grasp_contacts services, moving the hand through MoveGripper / GripperCommand actions.</description>
  </class>
</library>
