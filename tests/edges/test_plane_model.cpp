#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "edges/plane_model.h"

namespace seamline {
namespace {

// A covariance with eigenvalues `lambda` (ascending) along a random rotation.
Eigen::Matrix3d covarianceWith(const Eigen::Vector3d& lambda, std::mt19937& rng, Eigen::Vector3d& smallest) {
  std::normal_distribution<double> g(0, 1);
  const Eigen::Quaterniond q = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
  const Eigen::Matrix3d r = q.toRotationMatrix();
  smallest = r.col(0);
  return r * lambda.asDiagonal() * r.transpose();
}

// The closed form agrees with Eigen's iterative solver on patches as flat as a
// plate seen by a good sensor (1e-4) and as rough as an edge (0.3).
TEST(SmallestEigen, AgreesWithTheIterativeSolverOnFlatAndRoughPatches) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 2000; ++i) {
    // Patches of a few cm (1e-4 m^2 spreads), the smallest spread from 1e-4 of
    // the next to half of it.
    const double big = 1e-4 * (0.5 + u(rng)), mid = big * (0.2 + 0.8 * u(rng));
    const double flat = mid * std::pow(10.0, -4 + 3.7 * u(rng));
    Eigen::Vector3d truth;
    const Eigen::Matrix3d a = covarianceWith(Eigen::Vector3d(flat, mid, big), rng, truth);
    const edges::SmallestEigen e = edges::smallestEigen(a);
    ASSERT_TRUE(e.ok) << i;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(a);
    EXPECT_NEAR(e.lambda0, es.eigenvalues()(0), 1e-12 * e.trace) << i;
    EXPECT_NEAR(e.lambda1, es.eigenvalues()(1), 1e-12 * e.trace) << i;
    EXPECT_NEAR(e.trace, es.eigenvalues().sum(), 1e-15) << i;
    EXPECT_NEAR(e.vector.norm(), 1.0, 1e-12);
    // Within a microradian of the true direction (either sign).
    EXPECT_GT(std::abs(e.vector.dot(truth)), std::cos(1e-6)) << i;
  }
}

// Newton's steps from zero stall when lambda0 nears lambda1 (edges, blobs):
// the closed form takes over there and stays right.
TEST(SmallestEigen, RoughPatchesWhereNewtonStallsAreSolvedToo) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 500; ++i) {
    const double big = 1e-4, mid = big * (0.3 + 0.7 * u(rng)), small = mid * (0.9 + 0.09 * u(rng));
    Eigen::Vector3d truth;
    const Eigen::Matrix3d a = covarianceWith(Eigen::Vector3d(small, mid, big), rng, truth);
    const edges::SmallestEigen e = edges::smallestEigen(a);
    ASSERT_TRUE(e.ok) << i;
    EXPECT_NEAR(e.lambda0, small, 1e-10 * e.trace) << i;
    EXPECT_NEAR(e.lambda1, mid, 1e-10 * e.trace) << i;
    EXPECT_GT(std::abs(e.vector.dot(truth)), std::cos(1e-5)) << i;
  }
}

TEST(SmallestEigen, NoDirectionForAnIsotropicBlob) {
  // Isotropic: every direction is an eigenvector, none is the normal.
  EXPECT_FALSE(edges::smallestEigen(2e-5 * Eigen::Matrix3d::Identity()).ok);
  EXPECT_FALSE(edges::smallestEigen(Eigen::Matrix3d::Zero()).ok);
  EXPECT_FALSE(edges::smallestEigen(Eigen::Matrix3d::Constant(std::nan(""))).ok);
  // A disc: the smallest is single, the normal is found.
  Eigen::Matrix3d disc = Eigen::Matrix3d::Zero();
  disc(0, 0) = disc(1, 1) = 1e-4;
  const edges::SmallestEigen e = edges::smallestEigen(disc);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(std::abs(e.vector.z()), 1.0, 1e-12);
  EXPECT_NEAR(e.lambda0, 0.0, 1e-18);
}

// fitPlane's fast path gives the plane of the accurate one.
TEST(FitPlane, FastAndAccurateAgreeOnANoisyPlate) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0, 0.0005);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  edges::Moments m;
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.3, 1).normalized();
  Eigen::Vector3d e1, e2;
  edges::unitBasis(n, e1, e2);
  for (int i = 0; i < 60; ++i) m.add(u(rng) * e1 + u(rng) * e2 + g(rng) * n);
  const edges::PlaneFit fast = edges::fitPlane(m, Eigen::Vector3d(1, 2, 3), true);
  const edges::PlaneFit full = edges::fitPlane(m, Eigen::Vector3d(1, 2, 3), false);
  ASSERT_TRUE(fast.ok && full.ok);
  EXPECT_GT(std::abs(fast.plane.normal.dot(full.plane.normal)), std::cos(1e-6));
  EXPECT_NEAR(fast.rms, full.rms, 1e-9);
  EXPECT_NEAR(fast.variation, full.variation, 1e-9);
  EXPECT_NEAR(std::abs(fast.plane.d), std::abs(full.plane.d), 1e-9);
}

}  // namespace
}  // namespace seamline
