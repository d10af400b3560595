// The native tests' specification of "compose-frames": the answers that must grade right besides the
// expected one, and the mistakes (built from what the statement shows, with the reference maths of
// wasm/tests/reference.hpp, never the kind's own code) that must fire each misconception code.
#include "exercise_spec.hpp"

namespace rot::exercise::spec {

KindSpec specComposeFrames() {
  return {[](const Json& v) { return std::vector<Json>{nearby(v)}; },
          [](const Json& v) {
            const ref::M3 A = valueMatrix(v["values"], "R01"), B = valueMatrix(v["values"], "R12");
            const bool point = v["answer"]["type"] == "vector";
            // the reference's product, whichever way a student wrote it
            auto answer = [&](const ref::M3& m) {
              if (!point) return submit(flat(m));
              const ref::V3 q = ref::apply(m, valueVector(v["values"], "p"));
              return submit({q[0], q[1], q[2]});
            };
            std::map<std::string, Json> m{
                {"reversed-order", answer(ref::mul(B, A))},
                // ¹R₀ taken for ⁰R₁ (the first factor transposed)
                {"factor-transposed", answer(ref::mul(ref::transpose(A), B))},
            };
            // the way back, ²R₀ = (⁰R₂)ᵀ: a transposed matrix, or a point sent from frame 0 to frame 2
            const ref::M3 back = ref::mul(ref::transpose(B), ref::transpose(A));
            if (point)
              m["wrong-frame-direction"] = answer(back);
            else {
              m["transposed"] = answer(back);
              // the entrywise product of the two factors: not a rotation
              ref::M3 entrywise{};
              for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) entrywise[r][c] = A[r][c] * B[r][c];
              m["not-a-rotation"] = answer(entrywise);
            }
            return m;
          }};
}

}  // namespace rot::exercise::spec
