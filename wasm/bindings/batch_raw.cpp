// The number-only batches as plain wasm exports, for the facade's per-frame calls: a direct call with no
// embind invoker, because embind's eval-free invoker (-sDYNAMIC_EXECUTION=0, which the site's
// Content-Security-Policy needs: docs/security.md) allocates on every call. Each returns 0, or 1 after an
// error, whose message rot_batch_last_error() then gives (a NUL-terminated UTF-8 string in the module's
// memory).
#include <emscripten/emscripten.h>

#include <exception>
#include <string>

#include "batch.hpp"

namespace {
std::string lastError;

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
EMSCRIPTEN_KEEPALIVE const char* rot_batch_last_error() { return lastError.c_str(); }
EMSCRIPTEN_KEEPALIVE int rot_batch_quatMultiply(batch::Address a, batch::Address b, batch::Address out, int n,
                                                int checked) {
  return guarded([&] { batch::quatMultiply(a, b, out, n, checked != 0); });
}
EMSCRIPTEN_KEEPALIVE int rot_batch_matrixFromQuat(batch::Address q, batch::Address out, int n, int checked) {
  return guarded([&] { batch::matrixFromQuat(q, out, n, checked != 0); });
}
EMSCRIPTEN_KEEPALIVE int rot_batch_quatFromMatrix(batch::Address m, batch::Address out, int n, int checked) {
  return guarded([&] { batch::quatFromMatrix(m, out, n, checked != 0); });
}
EMSCRIPTEN_KEEPALIVE int rot_batch_slerp(batch::Address q0, batch::Address q1, batch::Address t,
                                         batch::Address out, int n, int checked) {
  return guarded([&] { batch::slerp(q0, q1, t, out, n, checked != 0); });
}
EMSCRIPTEN_KEEPALIVE int rot_batch_matMul(batch::Address a, batch::Address b, batch::Address out, int n,
                                          int checked) {
  return guarded([&] { batch::matMul(a, b, out, n, checked != 0); });
}
EMSCRIPTEN_KEEPALIVE int rot_batch_matApply(batch::Address m, batch::Address v, batch::Address out, int n,
                                            int checked) {
  return guarded([&] { batch::matApply(m, v, out, n, checked != 0); });
}
EMSCRIPTEN_KEEPALIVE int rot_batch_quatRotate(batch::Address q, batch::Address v, batch::Address out, int n,
                                              int checked) {
  return guarded([&] { batch::quatRotate(q, v, out, n, checked != 0); });
}
}
