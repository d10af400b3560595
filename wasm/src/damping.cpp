#include "rot/damping.hpp"

#include <cmath>
#include <string>

#include "rot/checks.hpp"
#include "rot/interpolation.hpp"

namespace rot {

double dampedSlerpFactor(double k, double dt) {
  requireFinite(k, "k");
  requireFinite(dt, "dt");
  if (k < 0) throw InvalidInput("k must be ≥ 0 (a rate in 1/s), got " + formatNumber(k));
  if (dt < 0) throw InvalidInput("dt must be ≥ 0 (seconds), got " + formatNumber(dt));
  return -std::expm1(-k * dt);
}

std::vector<Quat> turnTowards(const Quat& q, const Quat& target, double k, double dt, int frames,
                              bool naive) {
  requireUnit(q, "q");
  requireUnit(target, "target");
  const double alpha = dampedSlerpFactor(k, dt);  // checks k and dt in both modes
  if (frames < 0 || frames > 100000)
    throw InvalidInput("frames must be between 0 and 100000, got " + std::to_string(frames));
  const double step = naive ? k * dt : alpha;
  std::vector<Quat> out(frames);
  Quat cur = q;
  for (int i = 0; i < frames; ++i) out[i] = cur = slerp(cur, target, step, Path::Short);
  return out;
}

}  // namespace rot
