// Broken input through the chain (rostest: test/bad_input.test): named errors, no crash, recovery.
#include <camera_calibration_parsers/parse.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/package.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <opencv2/imgcodecs.hpp>

#include <boost/make_shared.hpp>

#include <cstring>
#include <functional>
#include <mutex>
#include <string>

namespace {

std::mutex mutex;
std::vector<diagnostic_msgs::DiagnosticStatus> errors;  // ERROR statuses seen since the last clear
ros::Time last_cloud;

struct Feed {
  ros::Publisher image[2], info[2];
  cv::Mat frame[2];
  sensor_msgs::CameraInfo calibration[2];

  explicit Feed(ros::NodeHandle& nh) {
    const std::string dir = ros::package::getPath("gripper_stereo_driver") + "/test/data/replay/";
    const char* side[2] = {"left", "right"};
    for (int k = 0; k < 2; ++k) {
      image[k] = nh.advertise<sensor_msgs::Image>(std::string("gripper_stereo/") + side[k] + "/image_raw", 2);
      info[k] = nh.advertise<sensor_msgs::CameraInfo>(std::string("gripper_stereo/") + side[k] + "/camera_info", 2);
      frame[k] = cv::imread(dir + side[k] + "_0000.png", cv::IMREAD_GRAYSCALE);
      std::string name;
      camera_calibration_parsers::readCalibration(dir + side[k] + ".yaml", name, calibration[k]);
      calibration[k].header.frame_id = "r_gripper_stereo_left_optical_frame";
    }
  }

  /// One pair; @p spoil changes the fresh messages before they are published (never after).
  void publish(const std::function<void(sensor_msgs::Image*, sensor_msgs::CameraInfo*)>& spoil, bool infos = true) {
    const ros::Time stamp = ros::Time::now();
    sensor_msgs::Image img[2];
    sensor_msgs::CameraInfo inf[2];
    for (int k = 0; k < 2; ++k) {
      img[k].header.stamp = stamp;
      img[k].header.frame_id = calibration[k].header.frame_id;
      img[k].width = frame[k].cols;
      img[k].height = frame[k].rows;
      img[k].encoding = "mono8";
      img[k].step = frame[k].cols;
      img[k].data.assign(frame[k].data, frame[k].data + frame[k].total());
      inf[k] = calibration[k];
      inf[k].header.stamp = stamp;
    }
    if (spoil) spoil(img, inf);
    for (int k = 0; k < 2; ++k) {
      image[k].publish(boost::make_shared<sensor_msgs::Image>(img[k]));
      if (infos) info[k].publish(boost::make_shared<sensor_msgs::CameraInfo>(inf[k]));
    }
  }
};

/// Feeds pairs at 10 Hz for @p seconds and returns whether a cloud newer than the start arrived.
bool feedFor(Feed& feed, double seconds,
             const std::function<void(sensor_msgs::Image*, sensor_msgs::CameraInfo*)>& spoil, bool infos = true) {
  const ros::Time start = ros::Time::now();
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::WallTime::now() < end) {
    feed.publish(spoil, infos);
    ros::WallDuration(0.1).sleep();
  }
  std::lock_guard<std::mutex> lock(mutex);
  return last_cloud > start;
}

/// An ERROR status whose message contains @p words was published.
bool errorNamed(const std::string& words) {
  std::lock_guard<std::mutex> lock(mutex);
  for (const auto& s : errors)
    if (s.message.find(words) != std::string::npos) return true;
  return false;
}

void clearErrors() {
  std::lock_guard<std::mutex> lock(mutex);
  errors.clear();
}

struct Case {
  const char* name;
  const char* words;  // what the error must say
  std::function<void(sensor_msgs::Image*, sensor_msgs::CameraInfo*)> spoil;
  bool infos;
};

}  // namespace

TEST(BadInput, EachProblemIsNamedAndTheChainRecovers) {
  ros::NodeHandle nh;
  ros::Subscriber d = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 50, boost::function<void(const diagnostic_msgs::DiagnosticArrayConstPtr&)>([](const auto& m) {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& s : m->status)
          if (s.level == diagnostic_msgs::DiagnosticStatus::ERROR) errors.push_back(s);
      }));
  ros::Subscriber c = nh.subscribe<sensor_msgs::PointCloud2>(
      "gripper_stereo/points2", 2, boost::function<void(const sensor_msgs::PointCloud2ConstPtr&)>([](const auto& m) {
        std::lock_guard<std::mutex> lock(mutex);
        last_cloud = m->header.stamp;
      }));
  Feed feed(nh);
  ASSERT_FALSE(feed.frame[0].empty()) << "replay test data missing";
  // Good data first: the chain works.
  bool ok = false;
  for (int i = 0; i < 3 && !ok; ++i) ok = feedFor(feed, 3.0, nullptr);
  ASSERT_TRUE(ok) << "no cloud from good pairs";

  const Case cases[] = {
      {"uncalibrated camera", "uncalibrated", [](sensor_msgs::Image*, sensor_msgs::CameraInfo* i) { i[0].K.fill(0.0); },
       true},
      {"size mismatch", "differ in size",
       [](sensor_msgs::Image* m, sensor_msgs::CameraInfo*) {
         m[1].width = 320;
         m[1].step = 320;
         m[1].data.resize(320 * m[1].height);
       },
       true},
      {"unsupported encoding", "unsupported encoding",
       [](sensor_msgs::Image* m, sensor_msgs::CameraInfo*) { m[0].encoding = m[1].encoding = "yuv422"; }, true},
      {"unsynchronised stamps", "unsynchronised",
       [](sensor_msgs::Image* m, sensor_msgs::CameraInfo* i) {
         m[1].header.stamp += ros::Duration(0.05);
         i[1].header.stamp += ros::Duration(0.05);
       },
       true},
      {"missing camera_info", "no data on", nullptr, false},
  };
  for (const Case& c : cases) {
    clearErrors();
    EXPECT_FALSE(feedFor(feed, 3.5, c.spoil, c.infos)) << c.name << ": a cloud came out of broken input";
    EXPECT_TRUE(errorNamed(c.words)) << c.name << ": no ERROR diagnostic saying '" << c.words << "'";
    ok = false;
    for (int i = 0; i < 3 && !ok; ++i) ok = feedFor(feed, 2.0, nullptr);
    EXPECT_TRUE(ok) << c.name << ": the chain did not resume with good pairs";
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "bad_input_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
