#include "showme/infotheory/sliding_entropy.hpp"

#include <string>

#include "showme/core/error.hpp"

namespace showme::infotheory {

void SlidingEntropy::remove(Bin bin) {
  if (!histogram_.remove(bin)) {
    throw InvalidInputError("sliding entropy: bin " + std::to_string(bin) + " removed but not in the window");
  }
}

void SlidingJointEntropy::remove(Bin first, Bin second) {
  if (!histogram_.remove(BinPair{first, second})) {
    throw InvalidInputError("sliding joint entropy: bins (" + std::to_string(first) + ", " + std::to_string(second) +
                            ") removed but not in the window");
  }
}

}  // namespace showme::infotheory
