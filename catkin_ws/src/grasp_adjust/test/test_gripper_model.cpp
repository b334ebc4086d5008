#include "grasp_adjust/gripper_model.h"

#include <gtest/gtest.h>

#include <fstream>

using grasp_adjust::Box;
using grasp_adjust::BoxId;
using grasp_adjust::GripperModel;
using grasp_adjust::ModelError;

TEST(GripperModel, DefaultsMatchDesignNotes) {
  const GripperModel m;
  EXPECT_TRUE(m.validate().empty());
  EXPECT_FLOAT_EQ(m.box(BoxId::kPalm).min.x(), 0.040f);
  EXPECT_FLOAT_EQ(m.box(BoxId::kPalm).max.x(), 0.138f);
  EXPECT_FLOAT_EQ(m.box(BoxId::kLeftFinger).min.y(), 0.0425f);
  EXPECT_FLOAT_EQ(m.box(BoxId::kRightFinger).max.y(), -0.0425f);
  EXPECT_FLOAT_EQ(m.box(BoxId::kSpace).max.x(), 0.185f);
  EXPECT_FLOAT_EQ(m.palmFrontCentre().x(), 0.138f);
  EXPECT_DOUBLE_EQ(m.maxOpening(), 0.09);
  const Box b = m.bounds();
  EXPECT_FLOAT_EQ(b.min.x(), 0.040f);
  EXPECT_FLOAT_EQ(b.max.x(), 0.185f);
  EXPECT_FLOAT_EQ(b.max.y(), 0.0755f);
}

TEST(GripperModel, ClassifiesPointsIntoNestedBoxes) {
  const GripperModel m;
  const unsigned target = m.classify(Eigen::Vector3f(0.16f, 0.0f, 0.0f));
  EXPECT_EQ(target, (1u << int(BoxId::kSpace)) | (1u << int(BoxId::kTarget)));
  EXPECT_EQ(m.classify(Eigen::Vector3f(0.1f, 0.0f, 0.0f)), 1u << int(BoxId::kPalm));
  EXPECT_EQ(m.classify(Eigen::Vector3f(0.16f, 0.05f, 0.0f)), 1u << int(BoxId::kLeftFinger));
  EXPECT_EQ(m.classify(Eigen::Vector3f(0.16f, -0.05f, 0.0f)), 1u << int(BoxId::kRightFinger));
  EXPECT_EQ(m.classify(Eigen::Vector3f(0.18f, 0.03f, 0.0f)), 1u << int(BoxId::kSpace));
  EXPECT_EQ(m.classify(Eigen::Vector3f(0.3f, 0.0f, 0.0f)), 0u);
}

TEST(GripperModel, PosedQueryFindsPointsInWorld) {
  const GripperModel m;
  // Gripper pointing down (Gx = -Wz) with its origin 0.3 m above the world origin.
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.linear() << 0, 1, 0, 0, 0, -1, -1, 0, 0;  // columns: Gx = (0,0,-1), Gy = (1,0,0), Gz = (0,-1,0)
  pose.translation() = Eigen::Vector3f(0, 0, 0.3f);
  const std::vector<Eigen::Vector3f> pts = {{0.f, 0.f, 0.14f}, {0.05f, 0.f, 0.14f}, {0.f, 0.f, 0.25f}};
  const auto in_target = m.pointsInBox(pts, pose, BoxId::kTarget);
  ASSERT_EQ(in_target.size(), 1u);
  EXPECT_EQ(in_target[0], 0);
  EXPECT_EQ(m.pointsInBox(pts, pose, BoxId::kLeftFinger), std::vector<int>{1});
  EXPECT_EQ(m.pointsInBox(pts, pose, BoxId::kPalm), std::vector<int>{2});
}

TEST(GripperModel, SegmentsMeetBoxesThroughAnyFaceAndNotWhenTheyStopShort) {
  Box b;
  b.min = Eigen::Vector3f(0.f, 0.f, 0.f);
  b.max = Eigen::Vector3f(1.f, 1.f, 1.f);
  EXPECT_TRUE(b.intersectsSegment({-1.f, 0.5f, 0.5f}, {2.f, 0.5f, 0.5f})) << "straight through";
  EXPECT_TRUE(b.intersectsSegment({0.5f, 0.5f, 0.5f}, {3.f, 3.f, 3.f})) << "from inside";
  EXPECT_TRUE(b.intersectsSegment({-1.f, -1.f, 0.5f}, {0.f, 0.f, 0.5f})) << "ending on an edge (closed box)";
  EXPECT_TRUE(b.intersectsSegment({0.5f, 2.f, 0.5f}, {0.5f, -1.f, 0.5f})) << "parallel to two axes";
  EXPECT_FALSE(b.intersectsSegment({-1.f, 0.5f, 0.5f}, {-0.1f, 0.5f, 0.5f})) << "stops short";
  EXPECT_FALSE(b.intersectsSegment({-1.f, 1.5f, 0.5f}, {2.f, 1.5f, 0.5f})) << "passes beside, parallel";
  EXPECT_FALSE(b.intersectsSegment({-1.f, 0.f, 0.5f}, {0.f, 2.5f, 0.5f})) << "misses a corner diagonally";
  EXPECT_FALSE(b.intersectsSegment({2.f, 2.f, 2.f}, {2.f, 2.f, 2.f})) << "a point outside";
  EXPECT_TRUE(b.intersectsSegment({0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f})) << "a point inside";
}

TEST(GripperModel, LoadsYamlAndOverridesBoxes) {
  const GripperModel m = GripperModel::fromYamlString("target: {min: [0.15, -0.01, -0.005], max: [0.17, 0.01, 0.005]}");
  EXPECT_FLOAT_EQ(m.box(BoxId::kTarget).min.x(), 0.15f);
  EXPECT_FLOAT_EQ(m.box(BoxId::kPalm).min.x(), 0.040f);  // untouched default
  const GripperModel f = GripperModel::fromYamlFile(std::string(TEST_DATA_DIR) + "/../../config/gripper_model.yaml");
  for (int i = 0; i < grasp_adjust::kNumBoxes; ++i) {
    EXPECT_TRUE(f.boxes()[i].min.isApprox(GripperModel().boxes()[i].min)) << grasp_adjust::boxName(BoxId(i));
    EXPECT_TRUE(f.boxes()[i].max.isApprox(GripperModel().boxes()[i].max)) << grasp_adjust::boxName(BoxId(i));
  }
}

TEST(GripperModel, SightBoxesComeFromTheFileOrAreTheCollisionBoxes) {
  const GripperModel d;
  for (BoxId id : {BoxId::kPalm, BoxId::kLeftFinger, BoxId::kRightFinger}) {
    EXPECT_EQ(d.sightBox(id).min, d.box(id).min) << boxName(id);
    EXPECT_EQ(d.sightBox(id).max, d.box(id).max) << boxName(id);
  }
  EXPECT_THROW(d.sightBox(BoxId::kSpace), std::invalid_argument);
  const GripperModel m = GripperModel::fromYamlString(
      "palm: {min: [0.03, -0.08, -0.03], max: [0.14, 0.08, 0.03]}\n"
      "sight: {palm: {min: [0.04, -0.045, -0.026], max: [0.138, 0.045, 0.026]}}");
  EXPECT_FLOAT_EQ(m.sightBox(BoxId::kPalm).max.y(), 0.045f);
  EXPECT_FLOAT_EQ(m.box(BoxId::kPalm).max.y(), 0.08f) << "the collision box is its own";
  EXPECT_EQ(m.sightBox(BoxId::kLeftFinger).max, m.box(BoxId::kLeftFinger).max) << "not given: the collision box";
  // The package's file: the URDF's links, inside the collision boxes.
  const GripperModel f = GripperModel::fromYamlFile(std::string(TEST_DATA_DIR) + "/../../config/gripper_model.yaml");
  for (BoxId id : {BoxId::kPalm, BoxId::kLeftFinger, BoxId::kRightFinger}) {
    EXPECT_LT(f.sightBox(id).size().y(), f.box(id).size().y()) << boxName(id);
  }
}

TEST(GripperModel, RejectsBadFilesWithTheField) {
  auto message = [](const std::string& text) {
    try {
      GripperModel::fromYamlString(text, "model.yaml");
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("palm: {min: [0, 0], max: [1, 1, 1]}").find("model.yaml: palm.min"), std::string::npos);
  EXPECT_NE(message("thumb: {min: [0, 0, 0], max: [1, 1, 1]}").find("unknown box 'thumb'"), std::string::npos);
  EXPECT_NE(message("palm: {min: [0, 0, 0], max: [1, .nan, 1]}").find("palm.max[1]"), std::string::npos);
  EXPECT_NE(message("palm: {min: [1, 0, 0], max: [0, 1, 1]}").find("palm: max must exceed min"), std::string::npos);
  EXPECT_NE(message("target: {min: [0.1, -0.01, -0.005], max: [0.17, 0.01, 0.005]}").find("inside the space box"),
            std::string::npos);
  EXPECT_NE(message("palm: [").find("malformed YAML"), std::string::npos);
  EXPECT_NE(message("max_opening: -1").find("max_opening"), std::string::npos);
  EXPECT_NE(message("sight: {space: {min: [0, 0, 0], max: [1, 1, 1]}}").find("sight: unknown link 'space'"),
            std::string::npos);
  EXPECT_NE(message("sight: {palm: {min: [1, 0, 0], max: [0, 1, 1]}}").find("sight.palm: max must exceed min"),
            std::string::npos);
  EXPECT_NE(message("sight: {palm: {min: [0, 0], max: [1, 1, 1]}}").find("sight.palm.min"), std::string::npos);
  EXPECT_NE(message("sight: [1, 2]").find("sight: expected a map"), std::string::npos);
  EXPECT_THROW(GripperModel::fromYamlFile("/nonexistent/model.yaml"), ModelError);
  GripperModel m;
  Box inverted;
  inverted.min = Eigen::Vector3f(1, 1, 1);
  EXPECT_THROW(m.setBox(BoxId::kPalm, inverted), ModelError);
  EXPECT_FLOAT_EQ(m.box(BoxId::kPalm).min.x(), 0.040f);  // nothing already held is lost
}
