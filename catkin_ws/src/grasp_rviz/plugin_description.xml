<library path="lib/libgrasp_rviz_plugins">
  <class name="grasp_rviz/FingertipPressure" type="grasp_rviz::FingertipPressureDisplay" base_class_type="rviz::Display">
    <description>Both PR2 fingertips' 22 pressure cells (reactive_tactile/PressureState) at their tf frames, coloured
      by pressure above the contact detector's baseline, with the touching cells framed.</description>
    <message_type>reactive_tactile/PressureState</message_type>
  </class>
  <class name="grasp_rviz/GraspPanel" type="grasp_rviz::GraspPanel" base_class_type="rviz::Panel">
    <description>Send grasp_adjust and pickup goals; show the last result of each (status, cost, features,
      timings).</description>
  </class>
</library>
