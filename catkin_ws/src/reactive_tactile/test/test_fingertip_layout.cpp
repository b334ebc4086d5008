#include "reactive_tactile/fingertip_layout.h"

#include <gtest/gtest.h>

using namespace reactive_tactile;

TEST(FingertipLayout, CellCountsPerRegion) {
  const FingertipLayout& l = FingertipLayout::get(Finger::kLeft);
  int count[4] = {0, 0, 0, 0};
  for (const Cell& c : l.cells()) ++count[static_cast<int>(c.region)];
  EXPECT_EQ(count[static_cast<int>(Region::kBack)], 1);
  EXPECT_EQ(count[static_cast<int>(Region::kSide)], 2);
  EXPECT_EQ(count[static_cast<int>(Region::kTip)], 4);
  EXPECT_EQ(count[static_cast<int>(Region::kPad)], 15);
  for (int i = 0; i < kCellsPerFinger; ++i) EXPECT_EQ(l.cell(i).index, i);
  EXPECT_EQ(l.cell(1).region, Region::kSide);
  EXPECT_EQ(l.cell(6).region, Region::kSide);
  EXPECT_EQ(l.cell(2).region, Region::kTip);
  EXPECT_EQ(l.cell(5).region, Region::kTip);
}

TEST(FingertipLayout, PadRowsRunFromTipToPalm) {
  const FingertipLayout& l = FingertipLayout::get(Finger::kLeft);
  EXPECT_EQ(FingertipLayout::padCell(0, 0), 7);
  EXPECT_EQ(FingertipLayout::padCell(4, 2), 21);
  for (int r = 1; r < kPadRows; ++r) {
    EXPECT_LT(l.cell(FingertipLayout::padCell(r, 1)).centre.x(), l.cell(FingertipLayout::padCell(r - 1, 1)).centre.x());
  }
  EXPECT_FLOAT_EQ(l.cell(7).centre.x(), 0.0265f);
  EXPECT_FLOAT_EQ(l.cell(19).centre.x(), 0.0025f);
  EXPECT_FLOAT_EQ(l.cell(7).centre.z(), 0.0056f);
  EXPECT_FLOAT_EQ(l.cell(9).centre.z(), -0.0056f);
  for (int i = 7; i < 22; ++i) {
    EXPECT_EQ(l.cell(i).row, (i - 7) / 3);
    EXPECT_EQ(l.cell(i).column, (i - 7) % 3);
    EXPECT_FLOAT_EQ(l.cell(i).centre.y(), -0.015f);
  }
  // The pad faces the other finger and the tip cells lie beyond every pad cell.
  EXPECT_LT(l.cell(12).normal.y(), -0.99f);
  for (int i = 2; i <= 5; ++i) EXPECT_GT(l.cell(i).centre.x(), l.cell(7).centre.x());
}

TEST(FingertipLayout, RightFingerMirrorsLeft) {
  const FingertipLayout& l = FingertipLayout::get(Finger::kLeft);
  const FingertipLayout& r = FingertipLayout::get(Finger::kRight);
  for (int i = 0; i < kCellsPerFinger; ++i) {
    EXPECT_FLOAT_EQ(r.cell(i).centre.x(), l.cell(i).centre.x());
    EXPECT_FLOAT_EQ(r.cell(i).centre.y(), -l.cell(i).centre.y());
    EXPECT_FLOAT_EQ(r.cell(i).centre.z(), -l.cell(i).centre.z());
    EXPECT_EQ(r.cell(i).region, l.cell(i).region);
    EXPECT_NEAR(r.cell(i).normal.norm(), 1.0f, 1e-6f);
  }
  EXPECT_GT(r.cell(12).normal.y(), 0.99f);
}

TEST(FingertipLayout, CountsPerNewton) {
  const FingertipLayout& l = FingertipLayout::get(Finger::kLeft);
  EXPECT_DOUBLE_EQ(l.toNewtons(0, 600), 1.0);
  EXPECT_DOUBLE_EQ(l.toNewtons(1, 400), 1.0);
  EXPECT_DOUBLE_EQ(l.toNewtons(3, 1200), 2.0);
  EXPECT_DOUBLE_EQ(l.toNewtons(12, 1600), 1.0);
  EXPECT_DOUBLE_EQ(l.toCounts(12, 0.5), 800.0);
}

TEST(FingertipLayout, CellAtFindsTheTouchedCell) {
  for (Finger finger : {Finger::kLeft, Finger::kRight}) {
    const FingertipLayout& layout = FingertipLayout::get(finger);
    // Every cell's own centre and normal find the cell itself.
    for (const Cell& c : layout.cells()) EXPECT_EQ(layout.cellAt(c.centre, c.normal), c.index);
    const float mirror = finger == Finger::kLeft ? 1.f : -1.f;
    // A touch on the pad face near the tip, off-centre towards +z (left), lands in row 0, column 0.
    EXPECT_EQ(layout.cellAt({0.027f, -0.015f * mirror, 0.006f * mirror}, {0, -mirror, 0}),
              FingertipLayout::padCell(0, 0));
    // The same point with a normal facing backwards is not a pad touch; far from every cell is none.
    EXPECT_NE(layout.cellAt({0.027f, -0.015f * mirror, 0.006f * mirror}, {0, mirror, 0}),
              FingertipLayout::padCell(0, 0));
    EXPECT_EQ(layout.cellAt({-0.05f, 0, 0}, {0, -mirror, 0}), -1);
    EXPECT_EQ(layout.cellAt({0.01f, 0, 0}, {0, 0, 0}), -1);
  }
}

TEST(FingertipLayout, BoxSizeIsThinAlongTheNormal) {
  for (const Finger f : {Finger::kLeft, Finger::kRight}) {
    for (const Cell& c : FingertipLayout::get(f).cells()) {
      const Eigen::Vector3f box = c.boxSize(0.001f);
      Eigen::Index thin = 0;
      c.normal.cwiseAbs().maxCoeff(&thin);
      EXPECT_FLOAT_EQ(box[thin], 0.001f) << "cell " << c.index;
      // The other two axes carry the face size, in order.
      EXPECT_FLOAT_EQ(box[thin == 0 ? 1 : 0], c.size[0]) << "cell " << c.index;
      EXPECT_FLOAT_EQ(box[thin == 2 ? 1 : 2], c.size[1]) << "cell " << c.index;
    }
  }
}
