<library path="lib/libgrasp_adjust_nodelets">
  <class name="grasp_adjust/adjust_grasp" type="grasp_adjust::AdjustGraspNodelet" base_class_type="nodelet::Nodelet">
    <description>Grasp adjustment action server (AdjustGrasp) and ScoreGrasp service on the latest point cloud.</description>
  </class>
</library>
