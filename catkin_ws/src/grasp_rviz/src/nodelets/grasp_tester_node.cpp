// The grasp tester as a node: it only talks to rviz and to action servers, so it gains nothing from a manager.
#include "grasp_tester.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "grasp_tester");
  ros::NodeHandle nh, pnh("~");
  grasp_rviz::GraspTester tester(nh, pnh);
  // Two threads: a blocking load_scene call must not stall the marker feedback or the action results.
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
