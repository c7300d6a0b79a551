#pragma once
// A level set as a solid of the seeder. In a 2D scenario the level set lives in the local 3D frame and is
// sampled in the vertical section: the 2D point (s, z) is the 3D point from + s·direction at height z.
#include <optional>

#include "../solids.hpp"
#include "level_set.hpp"

namespace inundate::geometry {

struct LevelSetSolid final : Solid {
  LevelSetSolid(LevelSet set, int dimension, std::optional<sc::VerticalSection> section, Vec3 lo, Vec3 hi)
      : set_(std::move(set)), dimension_(dimension), section_(std::move(section)), lo_(lo), hi_(hi) {
    if (section_) {
      const double ex = section_->to[0] - section_->from[0], ey = section_->to[1] - section_->from[1];
      const double length = std::hypot(ex, ey);
      direction_ = {ex / length, ey / length};
    }
  }
  Vec3 to_3d(const Vec3& x) const {
    if (dimension_ == 3 || !section_) return x;
    return {section_->from[0] + x.x * direction_[0], section_->from[1] + x.x * direction_[1], x.y};
  }
  double distance(const Vec3& x) const { return set_.distance(to_3d(x)); }
  bool contains(const Vec3& x) const override { return distance(x) < 0.0; }
  double wet_depth(const Vec3& x) const override { return -distance(x); }
  double clearance(const Vec3& x) const override { return distance(x); }
  void bounds(Vec3& a, Vec3& b) const override { a = lo_; b = hi_; }

 private:
  LevelSet set_;
  int dimension_;
  std::optional<sc::VerticalSection> section_;
  std::array<double, 2> direction_{1, 0};
  Vec3 lo_, hi_;
};

}  // namespace inundate::geometry
