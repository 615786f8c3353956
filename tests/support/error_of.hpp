// The message of the InvalidInput a call throws, for tests of bad input.
#pragma once

#include <string>

#include "arena/core/error.hpp"

namespace arena::test {

/// What `act()` throws as InvalidInput, or "" when it returns.
template <typename Act>
std::string errorOf(Act act) {
  try {
    act();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

}  // namespace arena::test
