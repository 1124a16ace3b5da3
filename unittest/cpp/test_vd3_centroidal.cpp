// The centroidal step of fix vd3/balance (src/VD3/vd3_centroidal.h) made by every generator
// alone, as the ranks make it: its own sums, the global means, and the cells without load
// paired with their donors through the merged fixed-size records. Checked against the step of
// all generators at once (centroidal_step): the same generators and weights (up to the shift
// of the weights, which only the step of all makes), with some cells empty and with more
// empty cells than a record holds (then the first KSPLIT are split and the rest wait).

#include "vd3_centroidal.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace LAMMPS_NS::VD3;

namespace {

Box unit_box()
{
  Box b;
  b.dimension = 2;
  for (int k = 0; k < 3; k++) {
    b.lo[k] = 0.0;
    b.hi[k] = b.prd[k] = 1.0;
    b.periodic[k] = b.images[k] = k < 2;
  }
  return b;
}

// random sums per generator: nempty of them (spread over the indices) without atoms, a few
// with one atom (no spread of their own)
std::vector<double> random_sums(int ngen, int nempty, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> s(NSUM * ngen, 0.0);
  const int stride = ngen / std::max(nempty, 1);
  for (int p = 0; p < ngen; p++) {
    if (p % stride == 1 && nempty-- > 0) continue;
    const double n = (p % 7 == 3) ? 1.0 : std::floor(5.0 + 100.0 * u(rng));
    double *q = s.data() + NSUM * p;
    q[0] = n * (0.5 + u(rng));
    q[1] = n;
    for (int k = 0; k < 2; k++) q[2 + k] = n * 0.01 * (u(rng) - 0.5);
    q[5] = n * 0.002 * (1.0 + u(rng)) + (q[2] * q[2] + q[3] * q[3]) / n;
  }
  return s;
}

// the step of every generator alone; returns the number of cells split
int local_step(const Box &b, int ngen, const double *sums, double toward, double gain,
               std::vector<double> &gen, std::vector<double> &w)
{
  const int axis[3] = {1, 1, 0};
  double lsum = 0.0, ssum = 0.0, nspread = 0.0;
  for (int p = 0; p < ngen; p++) {
    const double sp = cell_spread(sums + NSUM * p);
    lsum += sums[NSUM * p];
    if (sp >= 0.0) ssum += sp, nspread += 1.0;
  }
  std::vector<double> spread(ngen);
  for (int p = 0; p < ngen; p++) {
    const double sp = cell_spread(sums + NSUM * p);
    spread[p] = sp >= 0.0 ? sp : ssum / nspread;
    const double *s = sums + NSUM * p;
    if (s[1] > 0.0)
      for (int k = 0; k < 3; k++) gen[3 * p + k] += toward * s[2 + k] / s[1];
  }
  double merged[NSPLIT], rec[NSPLIT];
  split_record(0, ngen, sums, toward, gen.data(), spread[0], w[0], merged);
  for (int p = 1; p < ngen; p++) {
    split_record(p, ngen, sums + NSUM * p, toward, gen.data() + 3 * p, spread[p], w[p], rec);
    merge_splits(rec, merged);
  }
  std::vector<int> fixed(ngen, 0);
  std::vector<double> gnew = gen, wnew = w;
  int nsplit = 0;
  for (int i = 0; i < KSPLIT; i++) {
    const double *d = merged + SPLIT_DONOR * i, *e = merged + KSPLIT * SPLIT_DONOR + SPLIT_EMPTY * i;
    if (d[0] <= 0.0 || e[0] >= ngen) break;
    const int ie = (int) e[0], ih = (int) d[1];
    split_donor(b, axis, d + 2, d[8], d + 5, e + 1, &gnew[3 * ie], &gnew[3 * ih]);
    wnew[ie] = d[9];
    fixed[ie] = fixed[ih] = 1;
    nsplit++;
  }
  for (int p = 0; p < ngen; p++)
    if (!fixed[p]) wnew[p] += weight_change(sums + NSUM * p, spread[p], lsum / ngen, 2, gain);
  gen = gnew;
  w = wnew;
  return nsplit;
}

void compare(int ngen, int nempty, int nsplit_expected)
{
  const Box b = unit_box();
  const int axis[3] = {1, 1, 0};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> gen(3 * ngen), w(ngen);
  for (int p = 0; p < ngen; p++) {
    gen[3 * p] = u(rng);
    gen[3 * p + 1] = u(rng);
    gen[3 * p + 2] = 0.5;
    w[p] = 0.001 * u(rng);
  }
  const std::vector<double> sums = random_sums(ngen, nempty, 11);
  std::vector<double> gall = gen, wall = w, gloc = gen, wloc = w;
  centroidal_step(b, axis, ngen, sums.data(), 0.3, 0.5, gall.data(), wall.data());
  ASSERT_EQ(local_step(b, ngen, sums.data(), 0.3, 0.5, gloc, wloc), nsplit_expected);
  const double shift = *std::min_element(wloc.begin(), wloc.end());
  int nseen = 0;
  for (int p = 0; p < ngen; p++) {
    const bool empty = sums[NSUM * p] <= 0.0;
    if (empty && nseen++ >= KSPLIT) {
      // beyond the record: waits for a later step (the step of all splits it at once)
      EXPECT_NE(gall[3 * p], gen[3 * p]);
      EXPECT_EQ(gloc[3 * p], gen[3 * p]);
      continue;
    }
    // with more empty cells than the record holds the step of all has more donors: compare
    // only the empty cells split by both
    if (nempty > KSPLIT && !empty) continue;
    for (int k = 0; k < 3; k++) EXPECT_EQ(gloc[3 * p + k], gall[3 * p + k]) << "generator " << p;
    if (nempty <= KSPLIT) EXPECT_NEAR(wloc[p] - shift, wall[p], 1e-15) << "weight " << p;
  }
  EXPECT_EQ(nseen, nempty);
}

}    // namespace

TEST(CentroidalLocal, PiecesMakeTheStepOfAll) { compare(40, 3, 3); }

TEST(CentroidalLocal, NoEmptyCells) { compare(40, 0, 0); }

TEST(CentroidalLocal, MoreEmptyCellsThanARecordHolds) { compare(200, 80, KSPLIT); }

// The factor on a cell's weight change over the steps of a move: doubles while the cell stays
// on one side of the mean load, up to GAIN_MAX; halves (not below 1) when it crosses; stays
// when the side is unknown or at the mean
TEST(CentroidalGain, DoublesOnOneSideHalvesOnACrossing)
{
  double f = 1.0;
  int last = 0;
  std::vector<double> seen;
  for (int side : {1, 1, 1, 1, 1, 1, 1, 1, -1, -1, 1, 0, 0}) {
    f = adapt_gain(f, side, last);
    last = side;
    seen.push_back(f);
  }
  const std::vector<double> want = {1, 2, 4, 8, 16, 32, 32, 32, 16, 32, 16, 16, 16};
  EXPECT_EQ(seen, want);
  EXPECT_EQ(adapt_gain(1.0, -1, 1), 1.0);
  EXPECT_EQ(adapt_gain(3.0, -1, -1), 6.0);
}

// The trend of a cell's load: the smaller of two gains of the same sign, none across a change
// of sign or without a gain
TEST(CentroidalGain, PersistentGainOfTwoMoves)
{
  EXPECT_EQ(persistent_gain(10.0, 4.0), 4.0);
  EXPECT_EQ(persistent_gain(3.0, 8.0), 3.0);
  EXPECT_EQ(persistent_gain(-6.0, -2.0), -2.0);
  EXPECT_EQ(persistent_gain(-1.0, -5.0), -1.0);
  EXPECT_EQ(persistent_gain(5.0, -5.0), 0.0);
  EXPECT_EQ(persistent_gain(0.0, 7.0), 0.0);
  EXPECT_EQ(persistent_gain(7.0, 0.0), 0.0);
}
