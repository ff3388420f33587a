#pragma once
// A raster of the floor for the layout metrics: which cells are floor,
// which are covered by an obstacle, each free cell's clearance (Euclidean
// distance transform) and the cells a walking disc can reach from a start.
// A raster on purpose: the metrics are an independent measure of a layout,
// not the exact machinery the checks and the solver share.
#include <cstdint>
#include <vector>

#include "geometry/polygon.h"

namespace f2s {

class OccupancyGrid {
 public:
  // `cell` is the side of a square cell (metres); obstacles are convex.
  OccupancyGrid(const Polygon& floor, const std::vector<std::vector<Vec2>>& obstacles, double cell);

  int nx() const { return nx_; }
  int nz() const { return nz_; }
  double cell() const { return cell_; }
  double cell_area() const { return cell_ * cell_; }
  Vec2 Center(int k) const;
  // Index of the cell holding p, or -1 outside the raster.
  int CellOf(const Vec2& p) const;
  bool Floor(int k) const { return floor_[k]; }
  bool Free(int k) const { return floor_[k] && !blocked_[k]; }
  // Distance from the cell centre to the nearest cell that is not free (or
  // to the raster's edge), less half a cell: how wide a disc centred here may be.
  double Clearance(int k) const { return clearance_[k]; }

  // Cells whose clearance is at least `radius`, flood-filled (8-connected)
  // from every such cell within `seed_radius` of a seed point. 1 = reached.
  std::vector<uint8_t> Reach(const std::vector<Vec2>& seeds, double radius, double seed_radius) const;
  // Cells with clearance at least `radius` (where a disc centre may stand).
  int StandableCount(double radius) const;

 private:
  Vec2 origin_;
  double cell_;
  int nx_ = 0, nz_ = 0;
  std::vector<uint8_t> floor_, blocked_;
  std::vector<double> clearance_;
};

}  // namespace f2s
