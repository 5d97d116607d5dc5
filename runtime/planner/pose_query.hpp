// Equation (1) of the paper: the explain-state frame that best fits a point on the board and
// where the visitor stands,
//   t* = argmin_t  α·|w − p_point(t)| + β·|p_user − p_person(t)|.
//
// Candidates are the frames of the explain state's graph whose fingertip touches the board
// (the contact flag), when there are any: a frame with the hand away from the board points at
// nothing, so matching its fingertip to a board point only finds frames in mid-reach, from
// which the leg would start with a jump of the hand. Visitor distance is measured on the floor
// (x, z): the visitor's height says nothing about where they stand.
//
// find() does not scan every candidate (10k frames on the default content; the scan was a fifth
// of a leg's planning): candidates are bucketed by where their fingertip is on the board, and
// the cells are visited in rings around the point until α · (distance to the ring) exceeds the
// best cost found; the frame found is the scan's (ties go to the lower frame).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "motion/motion_database.hpp"

namespace kiosk::planner {

struct PoseQueryWeights {
  float alpha = 1.0f;  // per metre of fingertip distance to the point
  float beta = 0.1f;   // per metre of visitor distance on the floor
};

class PoseQuery {
 public:
  // Collects the candidate frames once (allocation here, none in find()).
  explicit PoseQuery(const motion::MotionDatabase& db, PoseQueryWeights weights = {});

  // point_uvn: board frame (u, v, n) metres; visitor_world: world frame metres.
  std::uint32_t find(const Eigen::Vector3f& point_uvn, const Eigen::Vector3f& visitor_world) const;
  float cost(std::uint32_t frame, const Eigen::Vector3f& point_uvn, const Eigen::Vector3f& visitor_world) const;

  bool empty() const { return candidates_.empty(); }
  std::span<const std::uint32_t> candidates() const { return candidates_; }
  bool contact_only() const { return contact_only_; }

 private:
  float eq1_cost(const Eigen::Vector3f& tip_uvn, const Eigen::Vector2f& person_xz, const Eigen::Vector3f& point_uvn,
                 const Eigen::Vector3f& visitor_world) const;

  struct Best {
    float cost;
    std::uint32_t frame;
  };
  void build_grid();
  int column(float u) const;
  int row(float v) const;
  void scan_cell(int x, int y, const Eigen::Vector3f& point_uvn, const Eigen::Vector3f& visitor_world,
                 Best& best) const;

  const motion::MotionDatabase* db_;
  PoseQueryWeights weights_;
  std::vector<std::uint32_t> candidates_;  // ascending
  // Per candidate, packed cell by cell for find(): its frame, fingertip (u, v, n) on the board
  // and where the captured visitor stood on the floor (x, z).
  std::vector<std::uint32_t> frame_;
  std::vector<float> tip_u_, tip_v_, tip_n_, person_x_, person_z_;
  // The cells: square, `cell_m` wide from (u0, v0); cell (x, y)'s candidates are
  // [cell_begin_[y · columns + x], cell_begin_[y · columns + x + 1]).
  float u0_ = 0.0f, v0_ = 0.0f, cell_m_ = 0.05f;
  int columns_ = 1, rows_ = 1;
  std::vector<std::uint32_t> cell_begin_;
  bool contact_only_ = false;
};

}  // namespace kiosk::planner
