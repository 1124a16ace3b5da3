// The kernel correction of CSPH (src/CSPH/csph_correction.h): the inverse of a symmetric moment
// matrix, the eigenvalue bound and blend that keep free surfaces uncorrected, and the
// corrected gradient, which is exact for linear fields on lattices stretched or compressed in
// one direction (the rows of a shock tube) where the plain kernel sum is not.

#include "csph_correction.h"
#include "csph_kernel.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace LAMMPS_NS::CSPH;

namespace {

// M = sum_j V_j (x_j - x_i) (x) grad_i W_ij of the particle at the origin of a 2-D lattice with
// spacings ax, ay (rows aligned, as create_atoms on a stretched square lattice), Wendland C2 of
// smoothing length h; half = keep only x_j <= 0 (a free surface at x = 0); the raw gradient
// sum of f(x) = gx x + gy y into raw
void lattice_moments(double ax, double ay, double h, bool half, double gx, double gy, double *m,
                     double *raw)
{
  for (int a = 0; a < 6; a++) m[a] = 0.0;
  m[SZZ] = 1.0;
  raw[0] = raw[1] = 0.0;
  const double vol = ax * ay;
  const double gn = Kernel<WENDLAND_C2>::norm(2) / (h * h * h);
  const int nx = (int) (2.0 * h / ax) + 1, ny = (int) (2.0 * h / ay) + 1;
  for (int i = -nx; i <= (half ? 0 : nx); i++)
    for (int k = -ny; k <= ny; k++) {
      if (i == 0 && k == 0) continue;
      const double x = i * ax, y = k * ay, r = std::sqrt(x * x + y * y);
      if (r >= 2.0 * h) continue;
      // grad_i W_ij = G e with e = (x_j - x_i)/r: G = A g(q) / h^3
      const double G = gn * Kernel<WENDLAND_C2>::g(r / h);
      const double ex = x / r, ey = y / r;
      m[SXX] += vol * x * G * ex;
      m[SYY] += vol * y * G * ey;
      m[SXY] += vol * x * G * ey;
      const double df = gx * x + gy * y;
      raw[0] += vol * df * G * ex;
      raw[1] += vol * df * G * ey;
    }
}

// eigenvalues of a symmetric 2 x 2 block
void eig2(const double *m, double &lo, double &hi)
{
  const double t = 0.5 * (m[SXX] + m[SYY]), d = 0.5 * (m[SXX] - m[SYY]);
  const double r = std::sqrt(d * d + m[SXY] * m[SXY]);
  lo = t - r;
  hi = t + r;
}

}    // namespace

TEST(KernelCorrection, InverseOfSymmetricMatrices)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 200; n++) {
    // A A^T + 0.1 I: symmetric positive definite
    double a[3][3], m[6], b[6];
    for (auto &row : a)
      for (double &x : row) x = u(rng);
    double full[3][3];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        full[i][j] = (i == j ? 0.1 : 0.0);
        for (int k = 0; k < 3; k++) full[i][j] += a[i][k] * a[j][k];
      }
    m[SXX] = full[0][0], m[SYY] = full[1][1], m[SZZ] = full[2][2];
    m[SXY] = full[0][1], m[SXZ] = full[0][2], m[SYZ] = full[1][2];
    ASSERT_TRUE(invert_sym(m, b));
    const double B[3][3] = {{b[SXX], b[SXY], b[SXZ]}, {b[SXY], b[SYY], b[SYZ]}, {b[SXZ], b[SYZ], b[SZZ]}};
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        double s = 0.0;
        for (int k = 0; k < 3; k++) s += full[i][k] * B[k][j];
        EXPECT_NEAR(s, i == j ? 1.0 : 0.0, 1e-9) << "sample " << n;
      }
  }
  // singular (rank 1): refused, the output left alone
  double m[6] = {1, 1, 1, 1, 1, 1}, b[6] = {7, 7, 7, 7, 7, 7};
  EXPECT_FALSE(invert_sym(m, b));
  EXPECT_EQ(b[0], 7.0);
}

TEST(KernelCorrection, EigenvalueBoundIsBelowTheSmallestEigenvalue)
{
  const double diag[6] = {0.9, 1.2, 1.1, 0.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(min_eigen_bound(diag, 3), 0.9);
  EXPECT_DOUBLE_EQ(min_eigen_bound(diag, 2), 0.9);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3), d(0.5, 1.5);
  for (int n = 0; n < 500; n++) {
    const double m[6] = {d(rng), d(rng), 1.0, u(rng), 0.0, 0.0};
    double lo, hi;
    eig2(m, lo, hi);
    EXPECT_LE(min_eigen_bound(m, 2), lo + 1e-15);
  }
}

TEST(KernelCorrection, ExactGradientOnStretchedLattices)
{
  // spacings along x of 0.43 to 2.35 times the one across (the right and left star states of
  // the Sod strip) with h = 1.6 (m/rho)^(1/2) bounded below by 1.6: the plain sum is off by
  // 2.8 % at the widest spacing, the corrected one is exact
  const double gx = 0.7, gy = -1.3;
  for (double ax : {0.43, 1.0, 2.35}) {
    const double h = std::max(1.6, 1.6 * std::sqrt(ax));
    double m[6], raw[2], b[6];
    lattice_moments(ax, 1.0, h, false, gx, gy, m, raw);
    EXPECT_NEAR(m[SXY], 0.0, 1e-12);
    const double phi = kernel_correction(m, 2, b);
    ASSERT_EQ(phi, 1.0) << "a complete neighbourhood is corrected fully, ax " << ax;
    double g[2];
    sym_times(b, raw, 2, g);
    EXPECT_NEAR(g[0], gx, 1e-12 * std::fabs(gx)) << "ax " << ax;
    EXPECT_NEAR(g[1], gy, 1e-12 * std::fabs(gy)) << "ax " << ax;
    if (ax == 2.35) EXPECT_GT(std::fabs(raw[0] / gx - 1.0), 0.02) << "the uncorrected sum (2.8 %)";
  }
}

TEST(KernelCorrection, FreeSurfaceStaysUncorrected)
{
  double m[6], raw[2], b[6];
  lattice_moments(1.0, 1.0, 1.6, true, 1.0, 0.0, m, raw);
  double lo, hi;
  eig2(m, lo, hi);
  EXPECT_LT(lo, CORRECTION_NONE) << "half a kernel: the normal eigenvalue near 1/2";
  EXPECT_EQ(kernel_correction(m, 2, b), 0.0);
  EXPECT_EQ(b[SXX], 1.0);
  EXPECT_EQ(b[SYY], 1.0);
  EXPECT_EQ(b[SXY], 0.0);
}

TEST(KernelCorrection, BlendIsContinuous)
{
  // diag(l, 1.2): the weight of M^-1 rises linearly from CORRECTION_NONE to CORRECTION_FULL
  double prev = 0.0;
  for (int k = 0; k <= 40; k++) {
    const double l = 0.5 + 0.01 * k;
    const double m[6] = {l, 1.2, 1.0, 0.0, 0.0, 0.0};
    double b[6];
    const double phi = kernel_correction(m, 2, b);
    const double want = std::min(1.0, std::max(0.0, (l - CORRECTION_NONE) / (CORRECTION_FULL - CORRECTION_NONE)));
    EXPECT_NEAR(phi, want, 1e-12);
    EXPECT_NEAR(b[SXX], (1.0 - phi) + phi / l, 1e-12);
    EXPECT_LE(std::fabs(phi - prev), 0.05 + 1e-12);
    prev = phi;
  }
}

TEST(KernelCorrection, SymmetricVelocityGradient)
{
  // diagonal M and L: (B T + T B)/2 of T = sym(L M) is L
  const double b[6] = {1.0 / 0.9, 1.0 / 1.1, 1.0, 0.0, 0.0, 0.0};
  const double l[3] = {0.3, -0.2, 0.5};
  double t[6] = {l[0] * 0.9, l[1] * 1.1, l[2], 0.0, 0.0, 0.0};
  correct_sym_tensor(b, t);
  EXPECT_NEAR(t[SXX], l[0], 1e-15);
  EXPECT_NEAR(t[SYY], l[1], 1e-15);
  EXPECT_NEAR(t[SZZ], l[2], 1e-15);
  // B = I leaves any symmetric tensor unchanged
  const double id[6] = {1, 1, 1, 0, 0, 0};
  double s[6] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  correct_sym_tensor(id, s);
  const double want[6] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  for (int a = 0; a < 6; a++) EXPECT_DOUBLE_EQ(s[a], want[a]);
}

TEST(KernelCorrection, CompactLayoutRoundTrip)
{
  // the per-atom layout: 3-D six components, 2-D xx yy xy with zz standing in
  const double c3[6] = {1.1, 1.2, 1.3, 0.1, 0.2, 0.3}, c2[3] = {1.1, 1.2, 0.1};
  double s[6], back[6];
  sym_unpack(c3, 3, 7.0, s);
  for (int a = 0; a < 6; a++) EXPECT_EQ(s[a], c3[a]);
  sym_pack(s, 3, back);
  for (int a = 0; a < 6; a++) EXPECT_EQ(back[a], c3[a]);
  sym_unpack(c2, 2, 1.0, s);
  EXPECT_EQ(s[SXX], 1.1);
  EXPECT_EQ(s[SYY], 1.2);
  EXPECT_EQ(s[SZZ], 1.0);
  EXPECT_EQ(s[SXY], 0.1);
  EXPECT_EQ(s[SXZ], 0.0);
  EXPECT_EQ(s[SYZ], 0.0);
  sym_pack(s, 2, back);
  for (int a = 0; a < 3; a++) EXPECT_EQ(back[a], c2[a]);
}

// the density rate of correction kernel: the linear-exact rate in smooth flow (weight 1 - q^2
// of q = |rate| h / (c SMOOTH_RATE)), the number-density rate at shocks, where the two rates
// disagree, and where the sound speed gives no scale
TEST(KernelCorrection, SmoothDensityRateSwitch)
{
  const double h = 0.01, c = 1.0;
  // smooth: |rate| h / c = 0.001, q = 0.05: almost all of the linear-exact rate
  double rn = -0.1, rc = -0.101;
  const double q = 0.1 * h / (c * SMOOTH_RATE);
  EXPECT_DOUBLE_EQ(smooth_density_rate(rn, rc, h, c), rn + (1.0 - q * q) * (rc - rn));
  // the blend is continuous at q = 1 and the number-density rate beyond it (a shock front)
  rn = -SMOOTH_RATE * c / h;
  EXPECT_DOUBLE_EQ(smooth_density_rate(rn, 1.01 * rn, h, c), rn);
  EXPECT_DOUBLE_EQ(smooth_density_rate(10.0 * rn, 1.01 * 10.0 * rn, h, c), 10.0 * rn);
  EXPECT_NEAR(smooth_density_rate(0.999 * rn, 1.01 * 0.999 * rn, h, c), 0.999 * rn, 1e-4 * std::fabs(rn));
  // rates far apart (a singular N gives rc = 0): the number-density rate
  EXPECT_DOUBLE_EQ(smooth_density_rate(-0.1, 0.0, h, c), -0.1);
  EXPECT_DOUBLE_EQ(smooth_density_rate(-0.1, -0.13, h, c), -0.1);
  // no sound speed (a cold gas): no scale, the number-density rate
  EXPECT_DOUBLE_EQ(smooth_density_rate(-0.1, -0.101, h, 0.0), -0.1);
  // at rest: both zero
  EXPECT_DOUBLE_EQ(smooth_density_rate(0.0, 0.0, h, c), 0.0);
}
