// The slide's GLM code, corrected: a unit axis for angleAxis, quat (not quad), glMultMatrixf (not glmMultMatrixf).
//   glm::angleAxis(angle, axis): angle in RADIANS (glm::radians converts degrees), axis must be of length 1.
//   glm::quat(w, x, y, z): the constructor takes w first, but the four floats are stored x, y, z, w in memory.
//   q0 * q1 is R0 o R1: q1 acts first, then q0 (p' = q p q*, the course's order).
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>  // glm::quat, glm::angleAxis, glm::mat4_cast
#include <glm/gtc/type_ptr.hpp>    // glm::value_ptr

using namespace glm;

int main() {
  // 90 degrees about the direction (1, 1, 0): normalise it first, or q has norm sqrt(1.5) and scales as it turns.
  const quat q0 = angleAxis(radians(90.0f), normalize(vec3(1.0f, 1.0f, 0.0f)));
  const quat q1 = angleAxis(radians(30.0f), vec3(0.0f, 0.0f, 1.0f));
  const quat q = q0 * q1;  // first q1, then q0
  std::printf("|q0| = %.6f, q = (w %.4f, x %.4f, y %.4f, z %.4f)\n", length(q0), q.w, q.x, q.y, q.z);

  // Rotating a vector: q * v is q v q* for a unit q.
  const vec3 p(1.0f, 0.0f, 0.0f);
  const vec3 turned = q * p;
  std::printf("q p q* = (%.4f, %.4f, %.4f)\n", turned.x, turned.y, turned.z);

  // Memory order is x, y, z, w: value_ptr(q)[0] is x, not w.
  const float* raw = value_ptr(q);
  std::printf("memory: %.4f %.4f %.4f %.4f (x y z w)\n", raw[0], raw[1], raw[2], raw[3]);

  // Without shaders: the homogeneous matrix of q, handed to OpenGL's fixed pipeline (column-major, as GL expects).
  const mat4 rotation = mat4_cast(q);
  // glMultMatrixf(&rotation[0][0]);  // needs a GL context; the slide's glmMultMatrixf does not exist
  std::printf("mat4_cast(q) * p = (%.4f, %.4f, %.4f)\n", (rotation * vec4(p, 1.0f)).x, (rotation * vec4(p, 1.0f)).y,
              (rotation * vec4(p, 1.0f)).z);

  // With shaders: GLSL has no quaternion type, so convert in C++ and send a MODEL matrix as usual.
  return 0;
}
