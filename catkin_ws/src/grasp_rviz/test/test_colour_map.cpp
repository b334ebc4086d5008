#include "grasp_rviz/colour_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace grasp_rviz;

namespace {
float luminance(const Rgb& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }
}  // namespace

TEST(ColourMap, EndsOfEachMap) {
  const Rgb v0 = colourAt(ColourMap::kViridis, 0.0), v1 = colourAt(ColourMap::kViridis, 1.0);
  EXPECT_NEAR(v0.r, 0.267f, 1e-3);  // dark purple
  EXPECT_NEAR(v0.b, 0.329f, 1e-3);
  EXPECT_NEAR(v1.r, 0.993f, 1e-3);  // yellow
  EXPECT_NEAR(v1.g, 0.906f, 1e-3);
  const Rgb j0 = colourAt(ColourMap::kJet, 0.0), j1 = colourAt(ColourMap::kJet, 1.0);
  EXPECT_GT(j0.b, 0.4f);
  EXPECT_FLOAT_EQ(j0.r, 0.f);
  EXPECT_GT(j1.r, 0.4f);
  EXPECT_FLOAT_EQ(j1.b, 0.f);
  const Rgb g = colourAt(ColourMap::kGreyscale, 0.25);
  EXPECT_FLOAT_EQ(g.r, 0.25f);
  EXPECT_FLOAT_EQ(g.g, 0.25f);
  EXPECT_FLOAT_EQ(g.b, 0.25f);
}

TEST(ColourMap, ViridisAndGreyGetBrighterMonotonically) {
  for (ColourMap m : {ColourMap::kViridis, ColourMap::kGreyscale}) {
    float last = -1.f;
    for (int i = 0; i <= 100; ++i) {
      const float l = luminance(colourAt(m, i / 100.0));
      EXPECT_GT(l, last) << colourMapName(m) << " at " << i;
      last = l;
    }
  }
}

TEST(ColourMap, OutOfRangeAndNaNClampToTheEnds) {
  for (ColourMap m : colourMaps()) {
    const Rgb lo = colourAt(m, 0.0), hi = colourAt(m, 1.0);
    const Rgb below = colourAt(m, -3.0), above = colourAt(m, 7.0);
    const Rgb nan = colourAt(m, std::numeric_limits<double>::quiet_NaN());
    EXPECT_FLOAT_EQ(below.r, lo.r);
    EXPECT_FLOAT_EQ(above.g, hi.g);
    EXPECT_FLOAT_EQ(nan.b, lo.b) << "NaN must never draw as full scale";
    for (float c : {lo.r, lo.g, lo.b, hi.r, hi.g, hi.b}) {
      EXPECT_GE(c, 0.f);
      EXPECT_LE(c, 1.f);
    }
  }
}

TEST(ColourMap, NormaliseHandlesDegenerateRanges) {
  EXPECT_DOUBLE_EQ(normalise(5.0, 0.0, 10.0), 0.5);
  EXPECT_DOUBLE_EQ(normalise(-1.0, 0.0, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(normalise(11.0, 0.0, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(normalise(3.0, 2.0, 2.0), 0.0);  // one candidate: no range
  EXPECT_DOUBLE_EQ(normalise(3.0, 4.0, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(normalise(3.0, -std::numeric_limits<double>::infinity(), 2.0), 0.0);
  EXPECT_DOUBLE_EQ(normalise(std::nan(""), 0.0, 1.0), 0.0);
}

TEST(ColourMap, NamesAreDistinct) {
  EXPECT_STREQ(colourMapName(ColourMap::kViridis), "viridis");
  EXPECT_STREQ(colourMapName(ColourMap::kJet), "jet");
  EXPECT_STREQ(colourMapName(ColourMap::kGreyscale), "grey");
  EXPECT_EQ(colourMaps().size(), 3u);
}
