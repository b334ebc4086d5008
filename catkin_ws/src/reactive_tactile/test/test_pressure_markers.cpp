// The pressure_markers nodelet: lazy subscription, one marker per cell, pressed cells drawn red, bad input ignored.
#include "reactive_tactile/PressureState.h"

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

namespace {
bool waitFor(const std::function<bool()>& cond, double seconds) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(seconds);
  while (!cond()) {
    if (ros::WallTime::now() > until) return false;
    ros::WallDuration(0.01).sleep();
  }
  return true;
}
}  // namespace

TEST(PressureMarkers, LazyAndColouredByPressure) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<reactive_tactile::PressureState>("/test_pressure", 1);
  ros::WallDuration(1.0).sleep();
  EXPECT_EQ(pub.getNumSubscribers(), 0u) << "must not subscribe while nobody listens";
  visualization_msgs::MarkerArrayConstPtr last;
  ros::Subscriber sub = nh.subscribe<visualization_msgs::MarkerArray>(
      "/pressure_markers/markers", 1, [&](const visualization_msgs::MarkerArrayConstPtr& m) { last = m; });
  ASSERT_TRUE(waitFor([&] { return pub.getNumSubscribers() > 0; }, 10.0));

  reactive_tactile::PressureState msg;
  msg.l_finger_tip.assign(22, 1000);
  msg.r_finger_tip.assign(22, 1000);
  msg.header.stamp = ros::Time::now();
  pub.publish(msg);  // establishes the baseline
  ASSERT_TRUE(waitFor([&] { return last != nullptr; }, 10.0));
  ASSERT_EQ(last->markers.size(), 44u);
  for (const auto& m : last->markers) EXPECT_LT(m.color.r, 0.01f);

  // 8000 counts above baseline on pad cell 12 of the left finger: 5 N at 1600/N, full scale.
  reactive_tactile::PressureState pressed = msg;
  pressed.l_finger_tip[12] = 9000;
  last.reset();
  pressed.header.stamp = ros::Time::now();
  pub.publish(pressed);
  ASSERT_TRUE(waitFor([&] { return last != nullptr; }, 10.0));
  for (const auto& m : last->markers) {
    const bool hot = m.ns == "left" && m.id == 12;
    EXPECT_EQ(m.color.r > 0.99f, hot) << m.ns << " " << m.id;
  }
  EXPECT_EQ(last->markers[12].header.frame_id, "l_gripper_l_finger_tip_link");

  // Wrong cell count: no markers.
  reactive_tactile::PressureState bad = msg;
  bad.l_finger_tip.resize(5);
  last.reset();
  pub.publish(bad);
  EXPECT_FALSE(waitFor([&] { return last != nullptr; }, 1.0));

  sub.shutdown();
  EXPECT_TRUE(waitFor([&] { return pub.getNumSubscribers() == 0; }, 10.0)) << "must unsubscribe when released";
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_pressure_markers");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
