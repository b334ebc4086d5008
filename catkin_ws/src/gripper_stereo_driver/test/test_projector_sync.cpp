#include "gripper_stereo_driver/projector_sync.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <thread>

using namespace gripper_stereo_driver;

namespace {
constexpr int64_t kMs = 1000000;
}

TEST(StateMatcher, PairsFramesAndStatesInEitherOrder) {
  StateMatcher<int> m(0.001, 0.5, 10);
  std::vector<StateMatcher<int>::Routed> out;
  m.addFrame(100 * kMs, 1, out);  // frame first
  EXPECT_TRUE(out.empty());
  m.addState(100 * kMs, true, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].frame, 1);
  EXPECT_TRUE(out[0].lit);
  out.clear();
  m.addState(150 * kMs, false, out);        // state first
  m.addFrame(150 * kMs + kMs / 2, 2, out);  // within the 1 ms tolerance
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FALSE(out[0].lit);
  out.clear();
  m.addFrame(200 * kMs, 3, out);
  m.addState(203 * kMs, true, out);  // 3 ms off: a different exposure
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(m.pendingFrames(), 1u);
}

TEST(StateMatcher, CountsUnmatchedAndDroppedFrames) {
  StateMatcher<int> m(0.001, 0.5, 3);
  std::vector<StateMatcher<int>::Routed> out;
  m.addFrame(0, 0, out);
  m.addFrame(600 * kMs, 1, out);  // frame 0 waited longer than 0.5 s
  EXPECT_EQ(m.counters().unmatched, 1u);
  for (int k = 0; k < 4; ++k) m.addFrame((610 + 10 * k) * kMs, 2 + k, out);  // 5 waiting, room for 3
  EXPECT_EQ(m.counters().dropped, 2u);
  EXPECT_EQ(m.pendingFrames(), 3u);
  m.clear();
  EXPECT_EQ(m.pendingFrames(), 0u);
  m.addState(10 * kMs, true, out);  // after a clear, older stamps work again
  m.addFrame(10 * kMs, 9, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].frame, 9);
}

TEST(SerialProjectorBackend, SpeaksTheDocumentedLineProtocol) {
  // A pseudo-terminal stands in for the projector board.
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  const std::string slave = ptsname(master);
  std::string received;
  std::thread board([&] {
    std::string line;
    for (int k = 0; k < 2; ++k) {
      line.clear();
      char c;
      pollfd p{master, POLLIN, 0};
      while (poll(&p, 1, 2000) > 0 && read(master, &c, 1) == 1 && c != '\n') line += c;
      received += line + ";";
      const std::string answer = k == 0 ? "OK 2\n" : "ERR laser interlock open\n";
      ASSERT_EQ(write(master, answer.data(), answer.size()), static_cast<ssize_t>(answer.size()));
    }
  });
  SerialProjectorBackend backend(slave, 115200, 2.0);
  std::string error;
  EXPECT_TRUE(backend.setMode(ProjectorModeValue::kAlternate, error)) << error;
  EXPECT_FALSE(backend.setMode(ProjectorModeValue::kOn, error));
  EXPECT_NE(error.find("laser interlock open"), std::string::npos) << error;
  board.join();
  EXPECT_EQ(received, "MODE 2;MODE 1;");
  close(master);
}

TEST(SerialProjectorBackend, MissingDeviceIsAClearError) {
  SerialProjectorBackend backend("/dev/does_not_exist_projector", 115200, 0.1);
  std::string error;
  EXPECT_FALSE(backend.setMode(ProjectorModeValue::kOn, error));
  EXPECT_NE(error.find("/dev/does_not_exist_projector"), std::string::npos) << error;
  SerialProjectorBackend bad_baud("/dev/null", 12345, 0.1);
  EXPECT_FALSE(bad_baud.setMode(ProjectorModeValue::kOn, error));
  EXPECT_NE(error.find("baud"), std::string::npos) << error;
}
