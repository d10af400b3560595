// The native tests' specification of "matrix-to-euler": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specMatrixToEuler() {
  return {
      [](const Json& v) {
        // The other solution (away from the lock) or another member of the family (at it).
        const std::string seq = v["answer"]["sequence"];
        const bool proper = seq[0] == seq[2];
        std::vector<double> d = numbersOf(v["expected"]);
        const ref::M3 R = valueMatrix(v["values"], "R");
        const double sinMiddle = proper ? std::sin(d[1] * kDegToRad) : std::cos(d[1] * kDegToRad);
        std::vector<Json> eq = {withFields(v["expected"], {d[0] + 360, d[1], d[2] - 360})};
        if (std::abs(sinMiddle) > 1e-6) {
          eq.push_back(withFields(v["expected"], {d[0] + 180, proper ? -d[1] : 180 - d[1], d[2] + 180}));
        } else {
          // At the lock: shift the first and third angles against each other.
          const bool intrinsic = v["answer"]["kind"] == "intrinsic";
          for (double s2 : {1.0, -1.0}) {
            const ref::V3 t{d[0] + 40, d[1], d[2] - s2 * 40};
            if (ref::maxDiff(ref::eulerMatrix(seq, intrinsic, radians(t)), R) < 1e-9)
              eq.push_back(withFields(v["expected"], {t[0], t[1], t[2]}));
          }
          EXPECT_EQ(eq.size(), 2u) << "a lock variant must have a family of solutions";
        }
        return eq;
      },
      [](const Json& v) {
        const std::string seq = v["answer"]["sequence"];
        const bool intrinsic = v["answer"]["kind"] == "intrinsic";
        const ref::M3 R = valueMatrix(v["values"], "R");
        std::map<std::string, Json> m;
        // Angles of the other kind: extracted with the reference for the other reading.
        const Mat3 core = ref::toCore(R);
        const EulerAngles other = eulerFromMatrix(
            parseEulerSequence(seq), intrinsic ? EulerKind::Extrinsic : EulerKind::Intrinsic, core);
        const ref::V3 od{other.angles.x / kDegToRad, other.angles.y / kDegToRad, other.angles.z / kDegToRad};
        if (ref::maxDiff(ref::eulerMatrix(seq, intrinsic, radians(od)), R) > 0.05)
          m["intrinsic-extrinsic"] = submit({od[0], od[1], od[2]});
        const std::vector<double> d = numbersOf(v["expected"]);
        if (ref::maxDiff(ref::eulerMatrix(seq, intrinsic, radians({d[2], d[1], d[0]})), R) > 0.05 &&
            ref::maxDiff(ref::eulerMatrix(seq, !intrinsic, radians({d[2], d[1], d[0]})), R) > 0.05)
          m["reversed-triple"] = submit({d[2], d[1], d[0]});
        const ref::V3 rad = radians({d[0], d[1], d[2]});
        if (ref::maxDiff(ref::eulerMatrix(seq, intrinsic, radians(rad)), R) > 0.05)
          m["degrees-radians"] = submit({rad[0], rad[1], rad[2]});
        return m;
      }};
}

}  // namespace rot::exercise::spec
