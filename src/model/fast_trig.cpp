#include "catamaran_sim/model/fast_trig.h"

namespace catamaran_sim {
namespace model {

// One clone for AVX2 and one for any x86-64, picked at load time. The core is built with
// -ffp-contract=off, so both clones round every operation alike and give the same bits.
__attribute__((target_clones("avx2", "default")))
void sinCosArray(const double* x, double* s, double* c, int n) {
  for (int i = 0; i < n; ++i) sinCos(x[i], &s[i], &c[i]);
}

}  // namespace model
}  // namespace catamaran_sim
