#include "reactive_tactile/contact_detector.h"

#include <gtest/gtest.h>

#include <random>

using namespace reactive_tactile;

namespace {

/// Scripted pads: a per-cell offset, slow drift, Gaussian noise and pressed cells.
struct ScriptedPads {
  std::array<std::array<double, 22>, 2> offset{};
  std::array<std::array<double, 22>, 2> press{};  // counts added
  double drift = 0;                               // counts/s on every cell
  double noise = 0;
  std::mt19937 rng{3};
  ScriptedPads() {
    for (int f = 0; f < 2; ++f) {
      for (int i = 0; i < 22; ++i) offset[f][i] = 2000 + 37 * i + 500 * f;
    }
  }
  void read(double t, std::vector<int16_t>& l, std::vector<int16_t>& r) {
    std::normal_distribution<double> n(0.0, noise);
    l.resize(22);
    r.resize(22);
    for (int i = 0; i < 22; ++i) {
      l[i] = static_cast<int16_t>(offset[0][i] + drift * t + press[0][i] + (noise > 0 ? n(rng) : 0));
      r[i] = static_cast<int16_t>(offset[1][i] + drift * t + press[1][i] + (noise > 0 ? n(rng) : 0));
    }
  }
};

/// Runs the detector from t0 at 25 Hz for @p seconds; returns the first time a contact showed (or -1).
double run(ContactDetector& d, ScriptedPads& pads, double& t, double seconds) {
  std::vector<int16_t> l, r;
  double first = -1;
  for (const double end = t + seconds; t < end; t += 0.04) {
    pads.read(t, l, r);
    EXPECT_TRUE(d.update(t, l, r).empty());
    if (first < 0 && d.zeroed() && d.anyContact()) first = t;
  }
  return first;
}

}  // namespace

TEST(ContactDetector, ZeroingTakesTheMaxOfSpacedSamples) {
  ContactDetector d;
  ScriptedPads pads;
  double t = 0;
  std::vector<int16_t> l, r;
  // 50 samples 0.05 s apart are needed after construction (a full reset): 25 Hz samples are 0.04 s apart, so
  // every other sample is skipped until the spacing is met.
  int fed = 0;
  while (!d.zeroed()) {
    pads.read(t, l, r);
    l[5] = static_cast<int16_t>(pads.offset[0][5] + (fed == 7 ? 90 : 0));  // one high sample sets the baseline
    ASSERT_TRUE(d.update(t, l, r).empty());
    t += 0.04;
    ++fed;
    ASSERT_LT(fed, 200);
  }
  EXPECT_GE(fed, 50);
  EXPECT_EQ(d.baseline(Finger::kLeft, 0), static_cast<int>(pads.offset[0][0]));
  EXPECT_EQ(d.baseline(Finger::kRight, 21), static_cast<int>(pads.offset[1][21]));
  d.reset(ContactDetector::Reset::kShort);
  EXPECT_FALSE(d.zeroed());
  fed = 0;
  while (!d.zeroed()) {
    pads.read(t, l, r);
    ASSERT_TRUE(d.update(t, l, r).empty());
    t += 0.06;
    ++fed;
  }
  EXPECT_EQ(fed, 10);
}

TEST(ContactDetector, NoFalseContactsOnDriftAndNoiseButStepsAtOnce) {
  ContactDetector d;
  ScriptedPads pads;
  pads.drift = 8.0;  // counts/s, about a minute to cross the 125-count margin without tracking
  pads.noise = 15.0;
  double t = 0;
  run(d, pads, t, 5.0);  // zeroing: 50 samples 0.05 s apart from 25 Hz data take 4 s
  ASSERT_TRUE(d.zeroed());
  EXPECT_LT(run(d, pads, t, 120.0), 0) << "drift or noise made a contact";
  // A 300-count step on a tip cell (0.5 N): seen on the first sample after it.
  pads.press[1][3] = 300;
  const double step_time = t;
  const double seen = run(d, pads, t, 1.0);
  ASSERT_GE(seen, 0);
  EXPECT_LE(seen - step_time, 0.04 + 1e-9);
  EXPECT_TRUE(d.finger(Finger::kRight).touches(Region::kTip));
  EXPECT_FALSE(d.finger(Finger::kLeft).any());
  EXPECT_NEAR(d.finger(Finger::kRight).force, 300.0 / 600.0, 0.1);
  // Released: two samples back under half the margin.
  pads.press[1][3] = 0;
  run(d, pads, t, 0.2);
  EXPECT_FALSE(d.anyContact());
}

TEST(ContactDetector, PadRowsColumnsAndRegions) {
  ContactDetector d;
  ScriptedPads pads;
  double t = 0;
  run(d, pads, t, 5.0);
  pads.press[0][FingertipLayout::padCell(1, 0)] = 800;  // 0.5 N on the pad
  pads.press[0][FingertipLayout::padCell(3, 0)] = 800;
  pads.press[0][1] = 400;                               // a side cell, 1 N
  pads.press[1][0] = 200;                               // back cell, above the 125 margin
  pads.press[1][FingertipLayout::padCell(0, 2)] = 200;  // pad cell below the 225 pad margin: no contact
  run(d, pads, t, 0.1);
  const FingerContact& l = d.finger(Finger::kLeft);
  EXPECT_TRUE(l.touches(Region::kPad));
  EXPECT_TRUE(l.touches(Region::kSide));
  EXPECT_FALSE(l.touches(Region::kTip));
  EXPECT_EQ(l.deepest_row, 3);
  EXPECT_EQ(l.columns, 1u);
  EXPECT_NEAR(l.force, 0.5 + 0.5 + 1.0, 0.05);
  const FingerContact& r = d.finger(Finger::kRight);
  EXPECT_TRUE(r.touches(Region::kBack));
  EXPECT_FALSE(r.touches(Region::kPad));
  EXPECT_EQ(r.deepest_row, -1);
}

TEST(ContactDetector, BadInputIsRejectedWithoutLosingState) {
  ContactDetector d;
  ScriptedPads pads;
  double t = 0;
  run(d, pads, t, 5.0);
  pads.press[0][12] = 1000;
  run(d, pads, t, 0.1);
  ASSERT_TRUE(d.anyContact());
  std::vector<int16_t> l, r;
  pads.read(t, l, r);
  std::vector<int16_t> short_l(l.begin(), l.begin() + 5);
  EXPECT_NE(d.update(t, short_l, r).find("22 cells"), std::string::npos);
  EXPECT_NE(d.update(t - 1.0, l, r).find("non-monotonic"), std::string::npos);
  EXPECT_NE(d.update(t, std::vector<int16_t>(22, 0), std::vector<int16_t>(22, 0)).find("without pressure sensors"),
            std::string::npos);
  EXPECT_TRUE(d.anyContact());  // nothing already held is lost
  EXPECT_TRUE(d.update(t, l, r).empty());
}
