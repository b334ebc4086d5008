/**
 * @file fingertip_layout.h
 * @brief Geometry of the PR2 fingertip pressure pads: 22 capacitive cells per finger (design notes section 4).
 */
#pragma once

#include <Eigen/Core>

#include <array>
#include <string>

namespace reactive_tactile {

constexpr int kCellsPerFinger = 22;
constexpr int kPadRows = 5;
constexpr int kPadColumns = 3;

/// Region of a cell on the fingertip.
enum class Region { kBack, kSide, kTip, kPad };
const char* regionName(Region r);

enum class Finger { kLeft, kRight };

/// One sensing cell.
struct Cell {
  int index = 0;
  Region region = Region::kPad;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  ///< m, in the fingertip link frame
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  ///< outward unit normal of the sensing face
  Eigen::Vector2f size = Eigen::Vector2f::Zero();    ///< m, extent of the sensing face (two tangent directions)
  int row = -1;                                      ///< pad only: 0 (tip-most) .. 4 (palm-most)
  int column = -1;                                   ///< pad only: 0 (+z for the left finger) .. 2
  double counts_per_newton = 0;
  /// Size of the cell drawn as a box in the fingertip frame: @p thickness along the normal's main axis, the face
  /// size along the other two (for markers and rviz displays).
  Eigen::Vector3f boxSize(float thickness) const;
};

/**
 * @brief The 22 cells of one fingertip: 0 back, 1 and 6 the sides, 2-5 the tip (2 and 5 the corners), 7-21 the
 * 5 x 3 pad in rows from tip to palm. The right fingertip mirrors y and z of the left one.
 */
class FingertipLayout {
 public:
  static const FingertipLayout& get(Finger finger);

  const std::array<Cell, kCellsPerFinger>& cells() const { return cells_; }
  const Cell& cell(int index) const { return cells_.at(index); }
  Finger finger() const { return finger_; }
  /// Index of the pad cell at @p row (0 = tip) and @p column.
  static int padCell(int row, int column) { return 7 + row * kPadColumns + column; }
  /// Raw counts above baseline to newtons for cell @p index (600/N back and tip, 400/N sides, 1600/N pad).
  double toNewtons(int index, double counts) const { return counts / cells_.at(index).counts_per_newton; }
  /**
   * @brief The cell that senses a touch at @p point (fingertip frame, m) on a surface with outward normal
   * @p normal: among the cells facing within 45 deg of the normal, the one whose centre is nearest. -1 when no
   * cell faces that way or the nearest is more than @p max_distance away (a touch off the sensing surfaces).
   */
  int cellAt(const Eigen::Vector3f& point, const Eigen::Vector3f& normal, float max_distance = 0.01f) const;
  /// Newtons to counts (for the simulator's pads).
  double toCounts(int index, double newtons) const { return newtons * cells_.at(index).counts_per_newton; }

 private:
  explicit FingertipLayout(Finger finger);
  Finger finger_;
  std::array<Cell, kCellsPerFinger> cells_;
};

}  // namespace reactive_tactile
