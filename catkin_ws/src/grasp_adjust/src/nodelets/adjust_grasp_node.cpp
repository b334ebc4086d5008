#include "adjust_grasp_server.h"

/// Stand-alone node with the same server as the nodelet.
int main(int argc, char** argv) {
  ros::init(argc, argv, "adjust_grasp");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  grasp_adjust::AdjustGraspServer server(ros::NodeHandle(), ros::NodeHandle("~"));
  ros::waitForShutdown();
  return 0;
}
