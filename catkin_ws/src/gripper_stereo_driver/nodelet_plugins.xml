<library path="lib/libgripper_stereo_driver_nodelets">
  <class name="gripper_stereo_driver/camera_source" type="gripper_stereo_driver::CameraSourceNodelet" base_class_type="nodelet::Nodelet">
    <description>Two UVC webcams (V4L2, paired by timestamp) or a recorded pair, with camera_info_manager calibrations and set_camera_info services.</description>
  </class>
  <class name="gripper_stereo_driver/projector_sync" type="gripper_stereo_driver::ProjectorSyncNodelet" base_class_type="nodelet::Nodelet">
    <description>Sets the projector mode and routes raw pairs to the textured (lit) or plain (dark) stream by the projector state at their exposure.</description>
  </class>
  <class name="gripper_stereo_driver/rectify" type="gripper_stereo_driver::RectifyNodelet" base_class_type="nodelet::Nodelet">
    <description>Debayers, undistorts and rectifies both images of a stereo pair (maps built once per calibration).</description>
  </class>
  <class name="gripper_stereo_driver/disparity" type="gripper_stereo_driver::DisparityNodelet" base_class_type="nodelet::Nodelet">
    <description>Disparity of a rectified pair (OpenCV BM/SGBM or our AVX2 block matcher), stereo_image_proc's parameters with near-field defaults.</description>
  </class>
  <class name="gripper_stereo_driver/point_cloud" type="gripper_stereo_driver::PointCloudNodelet" base_class_type="nodelet::Nodelet">
    <description>Organised xyz+rgb cloud from disparity, plus a cropped, voxel-filtered cloud for the grasp planner.</description>
  </class>
  <class name="gripper_stereo_driver/texture_classifier" type="gripper_stereo_driver::TextureClassifierNodelet" base_class_type="nodelet::Nodelet">
    <description>Tags frames as projector-lit or not from their texture energy (free-running projector).</description>
  </class>
</library>
