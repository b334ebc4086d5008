#include "common.h"

#include <sensor_msgs/image_encodings.h>

#include <algorithm>

namespace gripper_stereo_driver {

CameraCalibration toCalibration(const sensor_msgs::CameraInfo& info) {
  CameraCalibration c;
  c.width = static_cast<int>(info.width);
  c.height = static_cast<int>(info.height);
  c.distortion_model = info.distortion_model.empty() ? "plumb_bob" : info.distortion_model;
  c.D = info.D;
  std::copy(info.K.begin(), info.K.end(), c.K.begin());
  std::copy(info.R.begin(), info.R.end(), c.R.begin());
  std::copy(info.P.begin(), info.P.end(), c.P.begin());
  if (info.binning_x > 1 || info.binning_y > 1 || info.roi.width > 0) c.width = 0;  // validate() names it
  return c;
}

void initImage(sensor_msgs::Image& msg, const std_msgs::Header& header, const std::string& encoding, int rows, int cols,
               int cv_type, cv::Mat& view) {
  msg.header = header;
  msg.encoding = encoding;
  msg.height = static_cast<uint32_t>(rows);
  msg.width = static_cast<uint32_t>(cols);
  msg.is_bigendian = false;
  msg.step = static_cast<uint32_t>(cols * CV_ELEM_SIZE(cv_type));
  msg.data.resize(static_cast<size_t>(msg.step) * rows);
  view = cv::Mat(rows, cols, cv_type, msg.data.data(), msg.step);
}

sensor_msgs::ImagePtr newImage(const std_msgs::Header& header, const std::string& encoding, int rows, int cols,
                               int cv_type, cv::Mat& view) {
  sensor_msgs::ImagePtr msg(new sensor_msgs::Image);
  initImage(*msg, header, encoding, rows, cols, cv_type, view);
  return msg;
}

cv::Mat viewOf(const sensor_msgs::Image& image, std::string& error) {
  namespace enc = sensor_msgs::image_encodings;
  int type;
  try {
    type = CV_MAKETYPE(
        enc::bitDepth(image.encoding) == 8 ? CV_8U : (enc::bitDepth(image.encoding) == 16 ? CV_16U : CV_32F),
        enc::numChannels(image.encoding));
    if (image.encoding == enc::TYPE_32FC1) type = CV_32FC1;
    if (image.encoding == enc::TYPE_16SC1) type = CV_16SC1;
  } catch (const std::exception&) {
    error = "unsupported encoding '" + image.encoding + "'";
    return cv::Mat();
  }
  const size_t row_bytes = static_cast<size_t>(image.width) * CV_ELEM_SIZE(type);
  if (image.width == 0 || image.height == 0) {
    error = "empty image";
    return cv::Mat();
  }
  if (image.step < row_bytes || image.data.size() < static_cast<size_t>(image.step) * image.height) {
    error = "image data is shorter than its size and step say";
    return cv::Mat();
  }
  return cv::Mat(static_cast<int>(image.height), static_cast<int>(image.width), type,
                 const_cast<uint8_t*>(image.data.data()), image.step);
}

}  // namespace gripper_stereo_driver
