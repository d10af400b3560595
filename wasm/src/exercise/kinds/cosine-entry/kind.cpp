// One entry of ⁰R₁ as a cosine: entry (row r, column c) is the cosine of
// the angle between axis r of frame 0 and axis c of frame 1. Reading (c, r) instead is the
// transposed convention. Variants whose answer is 0°, 90° or 180° are redrawn (at most 200 tries).
#include <cmath>

#include "../kinds.hpp"
#include "rot/exercise/kind_tools.hpp"

namespace rot::exercise {
namespace {
const char* kFrame0[3] = {"i_0", "j_0", "k_0"};
const char* kFrame1[3] = {"i_1", "j_1", "k_1"};

double angleDeg(double cosine) { return std::acos(std::max(-1.0, std::min(1.0, cosine))) / kDeg; }

class CosineEntry : public Kind {
 public:
  std::string name() const override { return "cosine-entry"; }
  std::vector<std::string> misconceptions() const override { return {"transposed"}; }
  Value defaults() const override { return {{"angleStepDeg", 30}, {"toleranceDeg", 0.5}}; }
  Variant generate(const Value& p, Rng& rng) const override {
    Mat3 R;
    int r = 0, c = 0;
    generateDistinct<int>(
        [&] {
          R = niceRotation(rng, intParam(p, "angleStepDeg"));
          r = rng.integer(0, 2);
          c = rng.integer(0, 2);
          return 0;
        },
        [&](const int&) {
          // The entry must tell (r, c) from (c, r), and its angle must not be 0°, 90° or 180°: an entry
          // 0 or ±1 is answered by looking, not by reading a cosine.
          const double answer = angleDeg(R[c][r]);
          const bool trivial = std::abs(std::remainder(answer, 90.0)) < 1;
          return r != c && !trivial && std::abs(answer - angleDeg(R[r][c])) > 1;
        });
    const double deg = angleDeg(R[c][r]);
    return {{{"R", matrixValue(R)}, {"axis0", textValue(kFrame0[r])}, {"axis1", textValue(kFrame1[c])}},
            {{"type", "number"}, {"fields", 1}, {"unit", "deg"}},
            fieldsOf(std::vector<double>{deg}),
            {{"R", rowMajorValue(R)}, {"r", r}, {"c", c}}};
  }
  Judgement judge(const Value& p, const Variant& v, const Answer& a) const override {
    const Mat3 R = matrixFromValue(v.hidden["R"]);
    const int r = v.hidden["r"].get<int>(), c = v.hidden["c"].get<int>();
    const double given = a.numbers[0];
    return judgeAgainst<double>(angleDeg(R[c][r]), {{"transposed", angleDeg(R[r][c])}}, [&](const double& d) {
      return std::abs(given - d) <= numberParam(p, "toleranceDeg");
    });
  }
};
}  // namespace
std::unique_ptr<Kind> makeCosineEntry() { return std::make_unique<CosineEntry>(); }
}  // namespace rot::exercise
