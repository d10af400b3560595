#include "module_numbers.hpp"

namespace batch {

using namespace rot;

Numbers numbersAt(Address address, int count, const char* what, size_t stride) {
  if (count < 0) throw InvalidInput(std::string(what) + " must not hold a negative number of numbers");
  if (static_cast<size_t>(count) % stride != 0)
    throw InvalidInput(std::string(what) + " must hold a multiple of " + std::to_string(stride) + " numbers");
  return {reinterpret_cast<const double*>(address), static_cast<size_t>(count)};
}

std::vector<Quat> quatsAt(Address address, int count, const char* what) {
  if (count < 0 || count % 4 != 0)
    throw InvalidInput(std::string(what) + " must hold 4 numbers per quaternion");
  const double* v = reinterpret_cast<const double*>(address);
  std::vector<Quat> q(static_cast<size_t>(count) / 4);
  for (size_t i = 0; i < q.size(); ++i) q[i] = quat(v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]);
  return q;
}

Quat oneQuatAt(Address address, int count, const char* what) {
  const std::vector<Quat> q = quatsAt(address, count, what);
  if (q.size() != 1) throw InvalidInput(std::string(what) + " must be one quaternion");
  return q[0];
}

void Result::begin() { numbers_.assign(1, 0.0); }
void Result::push(double x) { numbers_.push_back(x); }
void Result::push(const Quat& q) { numbers_.insert(numbers_.end(), {q.w, q.x, q.y, q.z}); }
void Result::push(const Vec3& v) { numbers_.insert(numbers_.end(), {v.x, v.y, v.z}); }
Address Result::done() {
  numbers_[0] = static_cast<double>(numbers_.size() - 1);
  return reinterpret_cast<Address>(numbers_.data());
}

Result& result() {
  static Result buffer;
  return buffer;
}

}  // namespace batch
