#include "tables/reader/hermite_weights.hpp"

#include "firmware/num/fixed_math.hpp"

namespace cograsp::tables {

HermiteWeights hermite_weights(num::Fixed<30> tau) {
  return hermite_basis<num::Fixed<30>, num::Fixed<25>>(tau);
}

}  // namespace cograsp::tables
