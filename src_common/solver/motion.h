// Prescribed motion of boundary objects (casedef/motion): wait, mvrect, mvrectace chains.
#pragma once
#include <vector>

#include "case/case_def.h"

namespace fsph {

struct ObjectMove {
  int mk;
  Vec3d disp;  // displacement over [t, t + dt]
  Vec3d vel;   // mean velocity over the interval, disp / dt
};

class MotionSet {
 public:
  explicit MotionSet(std::vector<MotionObject> objects) : objects_(std::move(objects)) {}
  bool empty() const { return objects_.empty(); }
  // Position offset of object k at time t, relative to its position at t = 0.
  Vec3d offset(std::size_t k, double t) const;
  std::vector<ObjectMove> advance(double t, double dt) const;

 private:
  std::vector<MotionObject> objects_;
};

}  // namespace fsph
