#include "solver/motion.h"

#include <stdexcept>

namespace fsph {

namespace {
const MotionSegment* find_segment(const MotionObject& o, int id) {
  for (const auto& s : o.segments)
    if (s.id == id) return &s;
  return nullptr;
}
Vec3d object_offset(const MotionObject& o, double t) {
  double end = o.finish >= 0 ? std::min(t, o.finish) : t;
  double tt = end - o.start;  // time spent moving
  Vec3d x{0, 0, 0}, vprev{0, 0, 0};
  const MotionSegment* s = find_segment(o, o.begin_mov);
  int guard = 0;
  while (s && tt > 0) {
    if (++guard > 100000) throw std::runtime_error("motion chain of mk " + std::to_string(o.ref_mk) + " loops without advancing");
    const double d = s->duration < 0 ? tt : std::min(tt, s->duration);
    if (s->kind == MotionSegment::Kind::mvrect) {
      x = x + d * s->vel;
      vprev = s->vel;
    } else if (s->kind == MotionSegment::Kind::mvrectace) {
      const Vec3d v0 = s->velprev ? vprev : s->vel;
      x = x + d * v0 + (0.5 * d * d) * s->ace;
      vprev = v0 + d * s->ace;
    } else {
      vprev = Vec3d{0, 0, 0};
    }
    tt -= d;
    if (s->duration < 0 || (s->duration == 0 && s->next == s->id)) break;
    s = s->next >= 0 ? find_segment(o, s->next) : nullptr;
  }
  return x;
}
}  // namespace

Vec3d MotionSet::offset(std::size_t k, double t) const { return object_offset(objects_.at(k), t); }

std::vector<ObjectMove> MotionSet::advance(double t, double dt) const {
  std::vector<ObjectMove> out;
  out.reserve(objects_.size());
  for (std::size_t k = 0; k < objects_.size(); ++k) {
    const Vec3d d = offset(k, t + dt) - offset(k, t);
    out.push_back({objects_[k].ref_mk, d, (1.0 / dt) * d});
  }
  return out;
}

}  // namespace fsph
