// Lists of numbers that cross the JS boundary through the module's memory, not through embind's `val`: the
// facade (web/core/module-arrays.js) copies a Float64Array into a buffer of the module and passes its address
// and length; a result is written into one buffer kept here, whose address is returned: its first number is
// how many numbers follow. The facade copies them out at once (the next call reuses the buffer). Plain
// numbers through embind cost far less code than Float64Arrays through `val` (issue 11: the module every page
// loads).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "batch.hpp"
#include "rot/rot.hpp"

namespace batch {

/// `count` numbers at `address`; `what` names them in the error when the count is not a multiple of `stride`.
struct Numbers {
  const double* data;
  size_t size;
};
Numbers numbersAt(Address address, int count, const char* what, size_t stride);

/// The quaternions of a list (4 numbers each), or one quaternion.
std::vector<rot::Quat> quatsAt(Address address, int count, const char* what);
rot::Quat oneQuatAt(Address address, int count, const char* what);

/// The result buffer: begin() empties it, push() appends, done() writes the count and returns its address.
class Result {
 public:
  void begin();
  void push(double x);
  void push(const rot::Quat& q);
  void push(const rot::Vec3& v);
  template <typename It>
  void push(It first, It last) {
    numbers_.insert(numbers_.end(), first, last);
  }
  Address done();

 private:
  std::vector<double> numbers_;
};
Result& result();

}  // namespace batch
