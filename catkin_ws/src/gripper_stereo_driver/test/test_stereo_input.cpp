#include "gripper_stereo_driver/stereo_input.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <unistd.h>

using namespace gripper_stereo_driver;
namespace fs = std::filesystem;

namespace {

/// A fresh directory under /tmp, removed with everything in it when the test ends.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "stereo_input_test_XXXXXX").string();
    if (::mkdtemp(&tmpl[0]) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string str() const { return path_.string(); }

 private:
  fs::path path_;
};

/// A 64x48 grey frame whose every pixel is @p value, so a test can tell which frame it got.
cv::Mat flat(int value, cv::Size size = {64, 48}) { return cv::Mat(size, CV_8UC1, cv::Scalar(value)); }

void writePng(const std::string& path, const cv::Mat& image) { ASSERT_TRUE(cv::imwrite(path, image)) << path; }

/// Writes left_%04d.png / right_%04d.png for values 10*i (left) and 10*i+5 (right), i in [0, n).
void writeSequence(const TempDir& dir, int n) {
  char name[64];
  for (int i = 0; i < n; ++i) {
    std::snprintf(name, sizeof(name), "left_%04d.png", i);
    writePng(dir.file(name), flat(10 * i));
    std::snprintf(name, sizeof(name), "right_%04d.png", i);
    writePng(dir.file(name), flat(10 * i + 5));
  }
}

ReplayConfig sequenceConfig(const TempDir& dir) {
  ReplayConfig c;
  c.left_source = dir.file("left_%04d.png");
  c.right_source = dir.file("right_%04d.png");
  c.rate_hz = 20.0;
  c.realtime = false;
  c.loop = false;
  c.backoff_initial_s = 0.01;
  c.backoff_max_s = 0.02;
  return c;
}

int valueOf(const cv::Mat& m) { return static_cast<int>(cv::mean(m)[0] + 0.5); }

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Helpers

TEST(Encoding, ConvertsGreyColourAndRejectsOtherTypes) {
  cv::Mat out;
  std::string error;
  ASSERT_TRUE(convertToEncoding(flat(7), PixelEncoding::kBgr8, out, error));
  EXPECT_EQ(out.type(), CV_8UC3);
  cv::Mat bgr(4, 4, CV_8UC3, cv::Scalar(10, 20, 30));
  ASSERT_TRUE(convertToEncoding(bgr, PixelEncoding::kMono8, out, error));
  EXPECT_EQ(out.type(), CV_8UC1);
  EXPECT_NEAR(out.at<uint8_t>(0, 0), 0.114 * 10 + 0.587 * 20 + 0.299 * 30, 1.0);
  cv::Mat bgra(4, 4, CV_8UC4, cv::Scalar(1, 2, 3, 255));
  ASSERT_TRUE(convertToEncoding(bgra, PixelEncoding::kBgr8, out, error));
  EXPECT_EQ(out.type(), CV_8UC3);
  EXPECT_FALSE(convertToEncoding(cv::Mat(4, 4, CV_16UC1, cv::Scalar(1000)), PixelEncoding::kMono8, out, error));
  EXPECT_TRUE(contains(error, "CV_16UC1")) << error;
  EXPECT_FALSE(convertToEncoding(cv::Mat(), PixelEncoding::kMono8, out, error));

  PixelEncoding e = PixelEncoding::kMono8;
  EXPECT_TRUE(parseEncoding("bgr8", e));
  EXPECT_EQ(e, PixelEncoding::kBgr8);
  EXPECT_FALSE(parseEncoding("rgb8", e));
  EXPECT_EQ(e, PixelEncoding::kBgr8);
  EXPECT_STREQ(encodingName(PixelEncoding::kMono8), "mono8");
}

TEST(Backoff, DoublesUpToTheCeilingAndResets) {
  Backoff b(0.5, 3.0);
  EXPECT_EQ(b.delay(), 0.0);
  b.failed();
  EXPECT_DOUBLE_EQ(b.delay(), 0.5);
  b.failed();
  EXPECT_DOUBLE_EQ(b.delay(), 1.0);
  b.failed();
  EXPECT_DOUBLE_EQ(b.delay(), 2.0);
  b.failed();
  EXPECT_DOUBLE_EQ(b.delay(), 3.0);
  for (int i = 0; i < 100; ++i) b.failed();
  EXPECT_DOUBLE_EQ(b.delay(), 3.0);
  b.reset();
  EXPECT_EQ(b.delay(), 0.0);
  EXPECT_THROW(Backoff(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(Backoff(2.0, 1.0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------------------------
// FramePairer

TEST(FramePairer, PairsFramesWithinToleranceWithTheMeanStamp) {
  FramePairer p(0.010);
  const cv::Mat l0 = flat(1), r0 = flat(2), l1 = flat(3), r1 = flat(4);
  p.addLeft(l0, 1.000);
  StereoFrame f;
  EXPECT_FALSE(p.pop(f)) << "no right frame yet";
  p.addRight(r0, 1.006);
  ASSERT_TRUE(p.pop(f));
  EXPECT_EQ(f.left.data, l0.data);
  EXPECT_EQ(f.right.data, r0.data);
  EXPECT_DOUBLE_EQ(f.stamp, 1.003);
  EXPECT_NEAR(f.skew, 0.006, 1e-12);
  EXPECT_EQ(f.sequence, 0u);
  // The right camera may run ahead: its frame waits for the left one.
  p.addRight(r1, 1.039);
  EXPECT_FALSE(p.pop(f));
  p.addLeft(l1, 1.033);
  ASSERT_TRUE(p.pop(f));
  EXPECT_EQ(f.left.data, l1.data);
  EXPECT_EQ(f.right.data, r1.data);
  EXPECT_EQ(f.sequence, 1u);
  EXPECT_EQ(p.pairs(), 2u);
  EXPECT_EQ(p.unmatchedLeft(), 0u);
  EXPECT_EQ(p.unmatchedRight(), 0u);
}

TEST(FramePairer, DropsAndCountsFramesWithoutAPartner) {
  FramePairer p(0.010);
  StereoFrame f;
  // The right camera skipped its frame near t = 0.035.
  p.addLeft(flat(0), 0.000);
  p.addRight(flat(0), 0.002);
  ASSERT_TRUE(p.pop(f));
  p.addLeft(flat(1), 0.033);
  p.addRight(flat(2), 0.068);
  EXPECT_FALSE(p.pop(f));
  EXPECT_EQ(p.unmatchedLeft(), 1u);
  EXPECT_EQ(p.pendingRight(), 1u);
  p.addLeft(flat(3), 0.066);
  ASSERT_TRUE(p.pop(f));
  EXPECT_EQ(valueOf(f.left), 3);
  EXPECT_EQ(valueOf(f.right), 2);
  // And the left camera skips one.
  p.addLeft(flat(4), 0.133);
  p.addRight(flat(5), 0.101);
  EXPECT_FALSE(p.pop(f));
  EXPECT_EQ(p.unmatchedRight(), 1u);
  EXPECT_EQ(p.unmatchedLeft(), 1u);
  EXPECT_EQ(p.pairs(), 2u);
}

TEST(FramePairer, MatchesEachFrameWithItsNearestPartner) {
  FramePairer p(0.020);
  StereoFrame f;
  p.addLeft(flat(1), 0.000);
  p.addLeft(flat(2), 0.015);
  p.addRight(flat(9), 0.012);
  // 0.000 is within tolerance of 0.012, but 0.015 is nearer: the pair is (0.015, 0.012).
  ASSERT_TRUE(p.pop(f));
  EXPECT_EQ(valueOf(f.left), 2);
  EXPECT_EQ(p.unmatchedLeft(), 1u);
  EXPECT_NEAR(f.skew, 0.003, 1e-12);
}

TEST(FramePairer, BoundsItsQueuesAndRestartsOnATimeJump) {
  FramePairer p(0.005, 4);
  for (int i = 0; i < 6; ++i) p.addLeft(flat(i), 0.1 * i);
  EXPECT_EQ(p.pendingLeft(), 4u);
  EXPECT_EQ(p.unmatchedLeft(), 2u);
  p.addLeft(flat(50), 0.05);  // older than the newest: the camera restarted
  EXPECT_EQ(p.pendingLeft(), 1u);
  EXPECT_EQ(p.unmatchedLeft(), 6u);
  p.addRight(flat(60), 0.052);
  StereoFrame f;
  ASSERT_TRUE(p.pop(f));
  EXPECT_EQ(valueOf(f.left), 50);
  p.addRight(flat(61), 1.0);
  p.clear();
  EXPECT_EQ(p.pendingRight(), 0u);
  EXPECT_EQ(p.unmatchedRight(), 0u) << "clear() is a reopen, not a drop";
  EXPECT_THROW(FramePairer(-0.001), std::invalid_argument);
  EXPECT_THROW(FramePairer(0.01, 0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------------------------
// ReplayInput: image sequences

TEST(ReplayInput, ValidatesPatternsAndSortsNaturally) {
  std::string error;
  EXPECT_TRUE(ReplayInput::validPattern("left_%04d.png", error));
  EXPECT_TRUE(ReplayInput::validPattern("100%%_%u.png", error));
  EXPECT_FALSE(ReplayInput::validPattern("left_%s.png", error));
  EXPECT_TRUE(contains(error, "unsupported conversion")) << error;
  EXPECT_FALSE(ReplayInput::validPattern("left_%d_%d.png", error));
  EXPECT_TRUE(contains(error, "exactly one")) << error;
  EXPECT_FALSE(ReplayInput::validPattern("left_%", error));
  EXPECT_TRUE(ReplayInput::naturalLess("l_2.png", "l_10.png"));
  EXPECT_FALSE(ReplayInput::naturalLess("l_10.png", "l_2.png"));
  EXPECT_TRUE(ReplayInput::naturalLess("a.png", "b.png"));
  EXPECT_TRUE(ReplayInput::naturalLess("l_1.png", "l_01.png"));
  EXPECT_FALSE(ReplayInput::naturalLess("l_1.png", "l_1.png"));
}

TEST(ReplayInput, PlaysASequenceWithSyntheticStampsAndEnds) {
  TempDir dir;
  writeSequence(dir, 3);
  ReplayInput in(sequenceConfig(dir));
  std::string error;
  ASSERT_TRUE(in.open(error)) << error;
  EXPECT_EQ(in.frameCount(), 3);
  StereoFrame f;
  double first = 0;
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(in.grab(f, error), GrabStatus::kOk) << error;
    EXPECT_EQ(f.left.type(), CV_8UC1);
    EXPECT_EQ(f.left.size(), cv::Size(64, 48));
    EXPECT_EQ(valueOf(f.left), 10 * i);
    EXPECT_EQ(valueOf(f.right), 10 * i + 5);
    EXPECT_EQ(f.sequence, static_cast<uint64_t>(i));
    if (i == 0) first = f.stamp;
    EXPECT_NEAR(f.stamp - first, i / 20.0, 1e-9);
  }
  EXPECT_NEAR(first, steadyClockSeconds(), 5.0) << "stamps are on the steady clock";
  EXPECT_EQ(in.grab(f, error), GrabStatus::kEndOfStream);
  EXPECT_EQ(in.grab(f, error), GrabStatus::kEndOfStream);
  EXPECT_EQ(in.stats().pairs, 3u);
}

TEST(ReplayInput, LoopsWithStampsStillIncreasing) {
  TempDir dir;
  writeSequence(dir, 2);
  ReplayConfig c = sequenceConfig(dir);
  c.loop = true;
  c.encoding = PixelEncoding::kBgr8;
  ReplayInput in(c);
  std::string error;
  StereoFrame f;
  double last = -1;
  for (int i = 0; i < 5; ++i) {
    ASSERT_EQ(in.grab(f, error), GrabStatus::kOk) << error;  // grab() opens a closed input itself
    EXPECT_EQ(f.left.type(), CV_8UC3);
    EXPECT_EQ(valueOf(f.left), 10 * (i % 2));
    EXPECT_GT(f.stamp, last);
    last = f.stamp;
  }
}

TEST(ReplayInput, RealtimePlaybackKeepsTheRateAndInterruptStopsAWait) {
  TempDir dir;
  writeSequence(dir, 2);
  ReplayConfig c = sequenceConfig(dir);
  c.realtime = true;
  c.loop = true;
  c.rate_hz = 50.0;
  ReplayInput in(c);
  std::string error;
  StereoFrame f;
  const double t0 = steadyClockSeconds();
  for (int i = 0; i < 4; ++i) ASSERT_EQ(in.grab(f, error), GrabStatus::kOk) << error;
  EXPECT_GE(steadyClockSeconds() - t0, 3 * 0.02 * 0.95) << "four frames at 50 Hz span three periods";

  c.rate_hz = 0.2;  // a 5 s wait between frames
  ReplayInput slow(c);
  ASSERT_EQ(slow.grab(f, error), GrabStatus::kOk) << error;
  std::thread stopper([&slow] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    slow.interrupt();
  });
  const double t1 = steadyClockSeconds();
  EXPECT_EQ(slow.grab(f, error), GrabStatus::kError);
  stopper.join();
  EXPECT_EQ(error, "interrupted");
  EXPECT_LT(steadyClockSeconds() - t1, 1.0);
}

TEST(ReplayInput, ReadsADirectoryInNaturalOrder) {
  TempDir dir;
  fs::create_directory(dir.file("l"));
  fs::create_directory(dir.file("r"));
  for (int i : {1, 2, 10}) {
    writePng(dir.file("l/img_" + std::to_string(i) + ".png"), flat(i));
    writePng(dir.file("r/img_" + std::to_string(i) + ".png"), flat(100 + i));
  }
  std::ofstream(dir.file("l/notes.txt")) << "not an image, ignored";
  ReplayConfig c = sequenceConfig(dir);
  c.left_source = dir.file("l");
  c.right_source = dir.file("r");
  ReplayInput in(c);
  std::string error;
  ASSERT_TRUE(in.open(error)) << error;
  EXPECT_EQ(in.frameCount(), 3);
  StereoFrame f;
  for (int expected : {1, 2, 10}) {
    ASSERT_EQ(in.grab(f, error), GrabStatus::kOk) << error;
    EXPECT_EQ(valueOf(f.left), expected);
    EXPECT_EQ(valueOf(f.right), 100 + expected);
  }
  writePng(dir.file("r/img_11.png"), flat(1));
  ReplayInput mismatched(c);
  EXPECT_FALSE(mismatched.open(error));
  EXPECT_TRUE(contains(error, "left has 3 frames but right has 4")) << error;
}

TEST(ReplayInput, MissingFileIsAnErrorNamingItAndPlaybackResumes) {
  TempDir dir;
  writeSequence(dir, 3);
  fs::remove(dir.file("right_0001.png"));
  ReplayInput in(sequenceConfig(dir));
  std::string error;
  ASSERT_TRUE(in.open(error)) << error;
  EXPECT_EQ(in.frameCount(), 3) << "a file missing on one side does not shorten the recording";
  StereoFrame f;
  ASSERT_EQ(in.grab(f, error), GrabStatus::kOk) << error;
  EXPECT_EQ(in.grab(f, error), GrabStatus::kError);
  EXPECT_TRUE(contains(error, "right image '" + dir.file("right_0001.png") + "' is missing")) << error;
  ASSERT_EQ(in.grab(f, error), GrabStatus::kOk) << error;
  EXPECT_EQ(valueOf(f.left), 20);
  EXPECT_EQ(in.stats().bad_frames, 1u);
}

TEST(ReplayInput, CorruptFileAndUnsupportedPixelTypeAreErrors) {
  TempDir dir;
  writeSequence(dir, 3);
  std::ofstream(dir.file("left_0001.png"), std::ios::binary) << "this is not a PNG";
  writePng(dir.file("left_0002.png"), cv::Mat(48, 64, CV_16UC1, cv::Scalar(40000)));
  ReplayInput in(sequenceConfig(dir));
  std::string error;
  StereoFrame f;
  ASSERT_EQ(in.grab(f, error), GrabStatus::kOk) << error;
  EXPECT_EQ(in.grab(f, error), GrabStatus::kError);
  EXPECT_TRUE(contains(error, "left_0001.png' cannot be decoded")) << error;
  EXPECT_EQ(in.grab(f, error), GrabStatus::kError);
  EXPECT_TRUE(contains(error, "left_0002.png'")) << error;
  EXPECT_TRUE(contains(error, "unsupported pixel type CV_16UC1")) << error;
  EXPECT_EQ(in.stats().bad_frames, 2u);
}

TEST(ReplayInput, LeftRightSizeMismatchIsAnErrorAndGoodFramesFollow) {
  TempDir dir;
  writeSequence(dir, 3);
  writePng(dir.file("right_0001.png"), flat(15, {32, 24}));
  ReplayInput in(sequenceConfig(dir));
  std::string error;
  StereoFrame f;
  ASSERT_EQ(in.grab(f, error), GrabStatus::kOk) << error;
  EXPECT_EQ(in.grab(f, error), GrabStatus::kError);
  EXPECT_TRUE(contains(error, "size mismatch")) << error;
  EXPECT_TRUE(contains(error, "is 64x48")) << error;
  EXPECT_TRUE(contains(error, "right_0001.png' is 32x24")) << error;
  ASSERT_EQ(in.grab(f, error), GrabStatus::kOk) << error;
  EXPECT_EQ(valueOf(f.right), 25);
}

TEST(ReplayInput, BadSourcesFailToOpenAndRecoverWhenFilesAppear) {
  TempDir dir;
  ReplayConfig c = sequenceConfig(dir);
  std::string error;
  {
    ReplayConfig bad = c;
    bad.left_source = dir.file("left_%s.png");
    ReplayInput in(bad);
    EXPECT_FALSE(in.open(error));
    EXPECT_TRUE(contains(error, "left replay pattern")) << error;
  }
  {
    ReplayConfig bad = c;
    bad.right_source = dir.file("nowhere.avi");
    ReplayInput in(bad);
    EXPECT_FALSE(in.open(error));
    EXPECT_TRUE(contains(error, "right replay source")) << error;
    EXPECT_TRUE(contains(error, "does not exist")) << error;
  }
  {
    ReplayConfig bad = c;
    bad.left_source.clear();
    ReplayInput in(bad);
    EXPECT_FALSE(in.open(error));
    EXPECT_TRUE(contains(error, "empty")) << error;
  }
  ReplayInput in(c);
  EXPECT_FALSE(in.open(error));
  EXPECT_TRUE(contains(error, "no replay files match")) << error;
  StereoFrame f;
  EXPECT_EQ(in.grab(f, error), GrabStatus::kError);
  EXPECT_TRUE(contains(error, "retrying in")) << error;
  EXPECT_FALSE(in.isOpen());
  writeSequence(dir, 1);  // the recording appears (a mounted disk, a finished copy)
  ASSERT_EQ(in.grab(f, error), GrabStatus::kOk) << error;
  EXPECT_EQ(in.stats().reopens, 1u);
  EXPECT_THROW(ReplayInput(ReplayConfig{"a", "b", 0.0}), std::invalid_argument);
}

TEST(ReplayInput, PatternStartsAtOneWhenThereIsNoFrameZero) {
  TempDir dir;
  writePng(dir.file("left_0001.png"), flat(1));
  writePng(dir.file("right_0001.png"), flat(2));
  ReplayInput in(sequenceConfig(dir));
  std::string error;
  StereoFrame f;
  ASSERT_EQ(in.grab(f, error), GrabStatus::kOk) << error;
  EXPECT_EQ(valueOf(f.left), 1);
  EXPECT_EQ(in.frameCount(), 1);
}

// ---------------------------------------------------------------------------------------------------------------
// ReplayInput: video files

namespace {
/// Writes @p n 64x48 frames of grey level base + 40 i as MJPG in AVI; false if this OpenCV cannot write it.
bool writeVideo(const std::string& path, int n, int base) {
  cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(64, 48), true);
  if (!w.isOpened()) return false;
  for (int i = 0; i < n; ++i) {
    cv::Mat frame(48, 64, CV_8UC3, cv::Scalar::all(base + 40 * i));
    w.write(frame);
  }
  return true;
}
}  // namespace

TEST(ReplayInput, PlaysTwoVideoFilesAndLoops) {
  TempDir dir;
  if (!writeVideo(dir.file("left.avi"), 4, 20) || !writeVideo(dir.file("right.avi"), 4, 30)) {
    GTEST_SKIP() << "this OpenCV build cannot write MJPG/AVI";
  }
  ReplayConfig c = sequenceConfig(dir);
  c.left_source = dir.file("left.avi");
  c.right_source = dir.file("right.avi");
  c.loop = true;
  ReplayInput in(c);
  std::string error;
  ASSERT_TRUE(in.open(error)) << error;
  EXPECT_EQ(in.frameCount(), -1);
  StereoFrame f;
  for (int i = 0; i < 6; ++i) {
    ASSERT_EQ(in.grab(f, error), GrabStatus::kOk) << "frame " << i << ": " << error;
    EXPECT_EQ(f.left.size(), cv::Size(64, 48));
    EXPECT_EQ(f.left.type(), CV_8UC1);
    // MJPG is lossy; a flat frame comes back within a few grey levels.
    EXPECT_NEAR(valueOf(f.left), 20 + 40 * (i % 4), 4) << "frame " << i;
    EXPECT_NEAR(valueOf(f.right), 30 + 40 * (i % 4), 4) << "frame " << i;
  }

  c.loop = false;
  ReplayInput once(c);
  for (int i = 0; i < 4; ++i) ASSERT_EQ(once.grab(f, error), GrabStatus::kOk) << error;
  EXPECT_EQ(once.grab(f, error), GrabStatus::kEndOfStream);
}

TEST(ReplayInput, VideoThatIsNotAVideoFailsToOpen) {
  TempDir dir;
  std::ofstream(dir.file("left.avi"), std::ios::binary) << "garbage, not a video";
  ReplayConfig c = sequenceConfig(dir);
  c.left_source = dir.file("left.avi");
  c.right_source = dir.file("left.avi");
  ReplayInput in(c);
  std::string error;
  StereoFrame f;
  // Depending on the backend the garbage is rejected at open or yields no frame; either way a clear error.
  EXPECT_EQ(in.grab(f, error), GrabStatus::kError);
  EXPECT_TRUE(contains(error, "left.avi")) << error;
}

// ---------------------------------------------------------------------------------------------------------------
// V4l2PairInput (no camera needed: only its failure paths)

TEST(V4l2PairInput, MissingDeviceIsAClearErrorAndGrabKeepsRetrying) {
  V4l2PairConfig c;
  c.left_device = "/dev/gripper_stereo_no_such_camera_left";
  c.right_device = "/dev/gripper_stereo_no_such_camera_right";
  c.backoff_initial_s = 0.01;
  c.backoff_max_s = 0.02;
  V4l2PairInput in(c);
  std::string error;
  EXPECT_FALSE(in.open(error));
  EXPECT_TRUE(contains(error, "left camera device '/dev/gripper_stereo_no_such_camera_left' does not exist")) << error;
  EXPECT_FALSE(in.isOpen());
  StereoFrame f;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(in.grab(f, error), GrabStatus::kError);
    EXPECT_TRUE(contains(error, "does not exist")) << error;
    EXPECT_TRUE(contains(error, "retrying in")) << error;
  }
  EXPECT_TRUE(contains(in.description(), "/dev/gripper_stereo_no_such_camera_right"));
  EXPECT_DOUBLE_EQ(in.pairer().tolerance(), 0.5 / 30.0) << "default tolerance is half a frame period";
  in.close();
}

TEST(V4l2PairInput, DevicesThatAreNotCamerasAreNamed) {
  TempDir dir;
  std::ofstream(dir.file("video0")) << "a plain file";
  V4l2PairConfig c;
  c.left_device = dir.file("video0");
  V4l2PairInput plain(c);
  std::string error;
  EXPECT_FALSE(plain.open(error));
  EXPECT_TRUE(contains(error, "is not a character device")) << error;

  if (::access("/dev/null", R_OK | W_OK) == 0) {
    c.left_device = "/dev/null";  // a character device, but no V4L2 capture
    V4l2PairInput null_dev(c);
    EXPECT_FALSE(null_dev.open(error));
    EXPECT_TRUE(contains(error, "'/dev/null' cannot be opened with V4L2")) << error;
  }
}

TEST(V4l2PairInput, RejectsUnusableConfigs) {
  V4l2PairConfig c;
  c.fps = 0;
  EXPECT_THROW(V4l2PairInput{c}, std::invalid_argument);
  c = V4l2PairConfig();
  c.fourcc = "MJ";
  EXPECT_THROW(V4l2PairInput{c}, std::invalid_argument);
  c = V4l2PairConfig();
  c.width = -1;
  EXPECT_THROW(V4l2PairInput{c}, std::invalid_argument);
  c = V4l2PairConfig();
  c.pair_tolerance_s = 0.004;
  EXPECT_DOUBLE_EQ(V4l2PairInput(c).pairer().tolerance(), 0.004);
}
