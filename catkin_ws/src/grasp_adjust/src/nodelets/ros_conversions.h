/**
 * @file ros_conversions.h
 * @brief Conversions between the grasp_adjust core and its ROS messages, shared by the server and its tools.
 */
#pragma once

#include "grasp_adjust/GraspCandidate.h"
#include "grasp_adjust/grasp_search.h"

#include <geometry_msgs/Pose.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <sensor_msgs/PointCloud2.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

namespace grasp_adjust {

/// Converts a pose message; returns an empty string on success or what is wrong (non-finite values, a quaternion
/// whose norm differs from 1 by more than @p tolerance).
std::string poseFromMsg(const geometry_msgs::Pose& msg, Eigen::Isometry3d& out, double tolerance = 1e-3);

/// True if @p cloud has float32 fields x, y and z.
bool hasXyzFields(const sensor_msgs::PointCloud2& cloud);

/// The x, y, z of @p msg (hasXyzFields() true, data complete) into @p out, keeping width, height and the frame; @p out
/// keeps its capacity, so a caller reusing it for clouds of one size allocates nothing. Ours: pcl::fromROSMsg first
/// copies the whole message into a fresh PCLPointCloud2 (10 MB for the gripper's organised xyz + rgb cloud) and the
/// points into a fresh cloud; in the pipeline that took 2.5-21 ms, this 1-2 ms.
void xyzFromMsg(const sensor_msgs::PointCloud2& msg, pcl::PointCloud<pcl::PointXYZ>* out);

/// Fills a candidate message (pose in @p frame_id at @p stamp).
GraspCandidate candidateToMsg(const GraspResult& r, double cost, const std::string& frame_id, const ros::Time& stamp);

/// Box model drawn at the given poses (one namespace per result rank), coloured from green (best) to red (worst).
visualization_msgs::MarkerArray resultMarkers(const GripperModel& model, const std::vector<GraspResult>& results,
                                              const std::string& frame_id, const ros::Time& stamp);

/// Points of the prepared cloud inside the boxes of @p pose, coloured by box (target green, space cyan, palm and
/// fingers red).
sensor_msgs::PointCloud2 boxPointsCloud(const GraspEvaluator& evaluator, const PoseOffset& pose,
                                        const std::string& frame_id, const ros::Time& stamp);

}  // namespace grasp_adjust
