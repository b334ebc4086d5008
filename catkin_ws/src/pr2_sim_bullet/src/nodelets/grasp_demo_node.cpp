// Demo client of the simulator: a top grasp of the object under the hand with the simulator's own actions (guarded
// descent, close, lift), printing each step; exits 0 when the object was lifted. Run by launch/demo_grasp.launch.
// (The paper's full pipeline, with the stereo cloud, grasp adjustment and the reactive grasp, comes with the
// integration issue.)
#include <actionlib/client/simple_action_client.h>
#include <pr2_sim_bullet/GetObjectPoses.h>
#include <reactive_tactile/GripperCommandAction.h>
#include <reactive_tactile/MoveGripperAction.h>
#include <ros/ros.h>

#include <cmath>

namespace {

geometry_msgs::PoseStamped topPose(double x, double y, double palm_z) {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = "world";
  p.pose.position.x = x;
  p.pose.position.y = y;
  p.pose.position.z = palm_z;
  p.pose.orientation.y = std::sin(M_PI / 4);  // G x pointing down
  p.pose.orientation.w = std::cos(M_PI / 4);
  return p;
}

bool objectPose(const std::string& name, geometry_msgs::Pose& out) {
  pr2_sim_bullet::GetObjectPoses srv;
  if (!ros::service::call("get_object_poses", srv)) return false;
  for (size_t i = 0; i < srv.response.names.size(); ++i) {
    if (srv.response.names[i] == name) {
      out = srv.response.poses[i];
      return true;
    }
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "grasp_demo");
  ros::NodeHandle pnh("~");
  std::string object;
  pnh.param<std::string>("object", object, "soup_can");
  actionlib::SimpleActionClient<reactive_tactile::MoveGripperAction> move("move_gripper", true);
  actionlib::SimpleActionClient<reactive_tactile::GripperCommandAction> gripper("gripper_command", true);
  if (!move.waitForServer(ros::Duration(60)) || !gripper.waitForServer(ros::Duration(60)) ||
      !ros::service::waitForService("get_object_poses", ros::Duration(60))) {
    ROS_ERROR("grasp_demo: the simulator's actions and services did not come up");
    return 1;
  }
  geometry_msgs::Pose start;
  if (!objectPose(object, start)) {
    ROS_ERROR("grasp_demo: no object '%s' in the scene", object.c_str());
    return 1;
  }
  ROS_INFO("grasp_demo: %s at (%.3f, %.3f, %.3f)", object.c_str(), start.position.x, start.position.y,
           start.position.z);
  // Over the object, fingertips 18 cm above the table (the paper's top pregrasp), then a guarded descent.
  reactive_tactile::MoveGripperGoal goal;
  goal.target_pose = topPose(start.position.x, start.position.y, 0.75 + 0.18 + 0.186);
  goal.speed = 0.1;
  move.sendGoalAndWait(goal, ros::Duration(30));
  ROS_INFO("grasp_demo: pregrasp: %s", move.getState().toString().c_str());
  goal.target_pose = topPose(start.position.x, start.position.y, 0.75 + 0.02 + 0.186);
  goal.speed = 0.05;
  goal.stop_on_contact = true;
  move.sendGoalAndWait(goal, ros::Duration(30));
  const auto descent = move.getResult();
  ROS_INFO("grasp_demo: descent: outcome %d (0 reached, 1 contact) %s, palm at z = %.3f", descent->outcome,
           descent->contact_link.c_str(), descent->final_pose.pose.position.z);
  reactive_tactile::GripperCommandGoal close;
  close.position = 0.0;
  close.max_effort = 40;
  gripper.sendGoalAndWait(close, ros::Duration(30));
  ROS_INFO("grasp_demo: close: gap %.4f m, effort %.1f N, stalled %d", gripper.getResult()->position,
           gripper.getResult()->effort, gripper.getResult()->stalled);
  goal.target_pose = topPose(start.position.x, start.position.y, descent->final_pose.pose.position.z + 0.10);
  goal.stop_on_contact = false;
  move.sendGoalAndWait(goal, ros::Duration(30));
  geometry_msgs::Pose lifted;
  objectPose(object, lifted);
  const double rise = lifted.position.z - start.position.z;
  ROS_INFO("grasp_demo: lift: %s rose %.3f m: %s", object.c_str(), rise, rise > 0.08 ? "GRASPED" : "NOT GRASPED");
  return rise > 0.08 ? 0 : 1;
}
