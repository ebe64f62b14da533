#include "sim/plant/state_vector_ops.hpp"

#include <cmath>

namespace cograsp::sim {
namespace {

// z = a x + b y (z may be x or y).
void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(z);
  const double* xd = NV_DATA_S(x);
  const double* yd = NV_DATA_S(y);
  double* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}

// z = c x (z may be x).
void scale(realtype c, N_Vector x, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(z);
  const double* xd = NV_DATA_S(x);
  double* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
}

void constant(realtype c, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(z);
  double* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c;
}

// z = Σ c_j X_j (z may be X_0, as SUNDIALS allows).
int linear_combination(int count, realtype* c, N_Vector* X, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(z);
  double* zd = NV_DATA_S(z);
  const double* x0 = NV_DATA_S(X[0]);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c[0] * x0[i];
  for (int j = 1; j < count; ++j) {
    const double* xj = NV_DATA_S(X[j]);
    const double cj = c[j];
    for (sunindextype i = 0; i < n; ++i) zd[i] += cj * xj[i];
  }
  return 0;
}

// sqrt(Σ (x_i w_i)² / n), in four partial sums so that the loop vectorises without reassociation
// flags.
realtype wrms_norm(N_Vector x, N_Vector w) {
  const sunindextype n = NV_LENGTH_S(x);
  const double* xd = NV_DATA_S(x);
  const double* wd = NV_DATA_S(w);
  double s[4] = {0, 0, 0, 0};
  sunindextype i = 0;
  for (; i + 4 <= n; i += 4)
    for (int k = 0; k < 4; ++k) {
      const double p = xd[i + k] * wd[i + k];
      s[k] += p * p;
    }
  for (; i < n; ++i) s[0] += (xd[i] * wd[i]) * (xd[i] * wd[i]);
  return std::sqrt((s[0] + s[1] + s[2] + s[3]) / static_cast<double>(n));
}

}  // namespace

void use_plain_vector_ops(N_Vector y) {
  y->ops->nvlinearsum = linear_sum;
  y->ops->nvscale = scale;
  y->ops->nvconst = constant;
  y->ops->nvlinearcombination = linear_combination;
  y->ops->nvwrmsnorm = wrms_norm;
}

}  // namespace cograsp::sim
