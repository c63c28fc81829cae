#include "catamaran_sim/model/fast_trig.h"

namespace catamaran_sim {
namespace model {

namespace {
constexpr int kChunk = 64;
}  // namespace

// One clone for AVX2 and one for any x86-64, picked at load time. The core is built with
// -ffp-contract=off, so both clones round every operation alike and give the same bits.
__attribute__((target_clones("avx2", "default")))
void sinCosArray(const double* x, double* s, double* c, int n) {
  for (int i = 0; i < n; ++i) sinCos(x[i], &s[i], &c[i]);
}

double sumOfCosines(const double* a, const double* w, const double* p, int n, double t) {
  double x[kChunk], s[kChunk], c[kChunk];
  double sum = 0.0;
  for (int start = 0; start < n; start += kChunk) {
    const int m = n - start < kChunk ? n - start : kChunk;
    for (int i = 0; i < m; ++i) x[i] = w[start + i] * t + p[start + i];
    sinCosArray(x, s, c, m);
    for (int i = 0; i < m; ++i) sum += a[start + i] * c[i];
  }
  return sum;
}

double sumOfCosineRates(const double* a, const double* w, const double* p, int n, double t) {
  double x[kChunk], s[kChunk], c[kChunk];
  double sum = 0.0;
  for (int start = 0; start < n; start += kChunk) {
    const int m = n - start < kChunk ? n - start : kChunk;
    for (int i = 0; i < m; ++i) x[i] = w[start + i] * t + p[start + i];
    sinCosArray(x, s, c, m);
    for (int i = 0; i < m; ++i) sum -= a[start + i] * w[start + i] * s[i];
  }
  return sum;
}

}  // namespace model
}  // namespace catamaran_sim
