// The skinning batches (rot/skinning.hpp) as plain wasm exports over addresses in the module's memory, as
// batch_raw.cpp does for the other per-frame batches: web/core/skinning.js's workspace fills the mesh and the
// bones in place and calls these once a frame, with no embind invoker and nothing allocated. Each returns 0,
// or 1 after an error, whose message rot_skinning_last_error() then gives (a NUL-terminated UTF-8 string in
// the module's memory).
#include <emscripten/emscripten.h>

#include <cstdint>
#include <exception>
#include <string>

#include "rot/skinning.hpp"

namespace {
std::string lastError;

using Address = uintptr_t;  // a byte address in the module's memory, 8-byte aligned (4 for the bone indices)
const double* doubles(Address a) { return reinterpret_cast<const double*>(a); }
const int32_t* ints(Address a) { return reinterpret_cast<const int32_t*>(a); }

template <typename F>
int guarded(F run) {
  try {
    run();
    return 0;
  } catch (const std::exception& e) {
    lastError = e.what();
    return 1;
  }
}
}  // namespace

extern "C" {
EMSCRIPTEN_KEEPALIVE const char* rot_skinning_last_error() { return lastError.c_str(); }

/// method 0: LBS over 3×4 matrices (12 per bone), 1: DLB over dual quaternions (8 per bone).
EMSCRIPTEN_KEEPALIVE int rot_skinning_run(int method, Address rest, Address bones, Address weights, int k,
                                          Address boneData, int boneCount, Address out, int n, int checked) {
  namespace s = rot::skinning;
  double* o = reinterpret_cast<double*>(out);
  return guarded([&] {
    if (method == 0)
      (checked ? s::linearBlend : s::unchecked::linearBlend)(doubles(rest), ints(bones), doubles(weights), k,
                                                             doubles(boneData), boneCount, o, n);
    else
      (checked ? s::dualQuatBlend : s::unchecked::dualQuatBlend)(doubles(rest), ints(bones), doubles(weights),
                                                                 k, doubles(boneData), boneCount, o, n);
  });
}
}
