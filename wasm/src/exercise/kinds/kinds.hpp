// The factories of the exercise kinds, declared from the one list (rot_kind_list.hpp, which the build
// makes from the folders of kinds/), and every kind made in that order.
#pragma once

#include <memory>
#include <vector>

#include "rot/exercise/kind.hpp"

namespace rot::exercise {

#define ROT_KIND(Factory) std::unique_ptr<Kind> make##Factory();
#include "rot_kind_list.hpp"
#undef ROT_KIND

inline std::vector<std::unique_ptr<Kind>> makeAllKinds() {
  std::vector<std::unique_ptr<Kind>> k;
#define ROT_KIND(Factory) k.push_back(make##Factory());
#include "rot_kind_list.hpp"
#undef ROT_KIND
  return k;
}

}  // namespace rot::exercise
