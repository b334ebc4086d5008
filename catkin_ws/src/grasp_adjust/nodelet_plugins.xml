<class_libraries>
<library path="lib/libgrasp_adjust_nodelets">
  <class name="grasp_adjust/adjust_grasp" type="grasp_adjust::AdjustGraspNodelet" base_class_type="nodelet::Nodelet">
    <description>Grasp adjustment action server (AdjustGrasp) and ScoreGrasp service on the latest point cloud.</description>
  </class>
</library>
<library path="lib/libgrasp_adjust_fusion_nodelets">
  <class name="grasp_adjust/cloud_fusion" type="grasp_adjust::CloudFusionNodelet" base_class_type="nodelet::Nodelet">
    <description>Fuses head and gripper clouds in an OctoMap with free-space clearing; publishes occupied voxels with normals and markers.</description>
  </class>
</library>
</class_libraries>
