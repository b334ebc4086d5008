// The simulator's actions and services end to end, through real clients (rostest: test/simulator_api.test).
#include <actionlib/client/simple_action_client.h>
#include <gripper_stereo_driver/SetProjectorMode.h>
#include <gtest/gtest.h>
#include <pr2_sim_bullet/GetObjectPoses.h>
#include <pr2_sim_bullet/LoadScene.h>
#include <reactive_tactile/GripperCommandAction.h>
#include <reactive_tactile/MoveGripperAction.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <cmath>

namespace {

using MoveClient = actionlib::SimpleActionClient<reactive_tactile::MoveGripperAction>;
using GripperClient = actionlib::SimpleActionClient<reactive_tactile::GripperCommandAction>;

/// Top-grasp orientation (G x down): the simulator's home.
geometry_msgs::PoseStamped topPose(double x, double y, double fingertips_z) {
  geometry_msgs::PoseStamped p;
  p.header.frame_id = "world";
  p.pose.position.x = x;
  p.pose.position.y = y;
  p.pose.position.z = fingertips_z + 0.186;  // the fingertips are 0.186 m ahead of the palm origin
  p.pose.orientation.y = std::sin(M_PI / 4);
  p.pose.orientation.w = std::cos(M_PI / 4);
  return p;
}

geometry_msgs::Pose canPose() {
  pr2_sim_bullet::GetObjectPoses srv;
  EXPECT_TRUE(ros::service::call("get_object_poses", srv));
  for (size_t i = 0; i < srv.response.names.size(); ++i) {
    if (srv.response.names[i] == "soup_can") return srv.response.poses[i];
  }
  ADD_FAILURE() << "no soup_can in the ground truth";
  return geometry_msgs::Pose();
}

}  // namespace

TEST(Simulator, ServicesReportAndRejectBadInput) {
  ASSERT_TRUE(ros::service::waitForService("get_object_poses", ros::Duration(30)));
  const geometry_msgs::Pose can = canPose();
  EXPECT_NEAR(can.position.x, 0.6, 0.01);
  EXPECT_NEAR(can.position.z, 0.80, 0.005);

  pr2_sim_bullet::LoadScene bad;
  bad.request.path = "/nonexistent/scene.yaml";
  ASSERT_TRUE(ros::service::call("load_scene", bad));
  EXPECT_FALSE(bad.response.success);
  EXPECT_NE(bad.response.message.find("/nonexistent/scene.yaml"), std::string::npos) << bad.response.message;
  EXPECT_NEAR(canPose().position.x, 0.6, 0.01) << "the running scene is kept";

  gripper_stereo_driver::SetProjectorMode mode;
  mode.request.mode = 7;
  ASSERT_TRUE(ros::service::call("set_projector_mode", mode));
  EXPECT_FALSE(mode.response.success);
  mode.request.mode = 1;
  ASSERT_TRUE(ros::service::call("set_projector_mode", mode));
  EXPECT_TRUE(mode.response.success);

  pr2_sim_bullet::LoadScene good;
  good.request.path = "tea_box_top.yaml";  // relative to the package's scenes/
  ASSERT_TRUE(ros::service::call("load_scene", good));
  EXPECT_TRUE(good.response.success) << good.response.message;
  pr2_sim_bullet::LoadScene back;
  back.request.path = "soup_can.yaml";
  ASSERT_TRUE(ros::service::call("load_scene", back));
  EXPECT_TRUE(back.response.success) << back.response.message;
}

TEST(Simulator, GuardedMoveStopsOnTheCanAndTheGripperHoldsIt) {
  MoveClient move("move_gripper", true);
  GripperClient gripper("gripper_command", true);
  ASSERT_TRUE(move.waitForServer(ros::Duration(30)));
  ASSERT_TRUE(gripper.waitForServer(ros::Duration(30)));
  std_srvs::Trigger reset;
  ASSERT_TRUE(ros::service::call("reset", reset));
  EXPECT_TRUE(reset.response.success);

  // An unnormalised quaternion is refused with a message that says so.
  reactive_tactile::MoveGripperGoal skewed;
  skewed.target_pose = topPose(0.6, 0.0, 0.9);
  skewed.target_pose.pose.orientation.w = 2.0;
  move.sendGoal(skewed);
  ASSERT_TRUE(move.waitForResult(ros::Duration(10)));
  EXPECT_EQ(move.getState(), actionlib::SimpleClientGoalState::ABORTED);
  EXPECT_EQ(move.getResult()->outcome, reactive_tactile::MoveGripperResult::FAILED);
  EXPECT_NE(move.getResult()->message.find("unit quaternion"), std::string::npos);

  // Down over the can with the guard: the open fingers pass it, the palm stops on its top.
  reactive_tactile::MoveGripperGoal down;
  down.target_pose = topPose(0.6, 0.0, 0.78);
  down.speed = 0.05;
  down.stop_on_contact = true;
  move.sendGoal(down);
  ASSERT_TRUE(move.waitForResult(ros::Duration(30)));
  EXPECT_EQ(move.getState(), actionlib::SimpleClientGoalState::SUCCEEDED);
  EXPECT_EQ(move.getResult()->outcome, reactive_tactile::MoveGripperResult::CONTACT);
  EXPECT_EQ(move.getResult()->contact_link, "soup_can");
  // The palm front (0.138 m ahead of the palm origin) rests on the can's top at 0.85 m.
  EXPECT_NEAR(move.getResult()->final_pose.pose.position.z - 0.138, 0.85, 0.01);

  reactive_tactile::GripperCommandGoal close;
  close.position = 0.0;
  close.max_effort = 40;
  gripper.sendGoal(close);
  ASSERT_TRUE(gripper.waitForResult(ros::Duration(30)));
  EXPECT_TRUE(gripper.getResult()->stalled);
  EXPECT_NEAR(gripper.getResult()->position, 0.065, 0.005) << "closed on the can";
  EXPECT_GT(gripper.getResult()->effort, 20);

  // Lift: the can comes along.
  reactive_tactile::MoveGripperGoal up;
  up.target_pose = topPose(0.6, 0.0, 0.95);
  up.target_pose.pose.position.z = move.getResult()->final_pose.pose.position.z + 0.10;
  up.speed = 0.05;
  move.sendGoal(up);
  ASSERT_TRUE(move.waitForResult(ros::Duration(30)));
  EXPECT_EQ(move.getResult()->outcome, reactive_tactile::MoveGripperResult::REACHED);
  EXPECT_GT(canPose().position.z, 0.88);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "simulator_api_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
