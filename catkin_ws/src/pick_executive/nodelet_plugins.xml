<library path="lib/libpick_executive_nodelets">
  <class name="pick_executive/pick_executive" type="pick_executive::PickExecutiveNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Pickup action: pregrasp, stereo cloud, grasp_adjust global/local search, reactive or plain grasp,
      lift and hold verdict.</description>
  </class>
</library>
