// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/reconstruction/local_fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <utility>
#include <random>

using namespace armrehab::core;

TEST(LocalQuadraticFit, reproduces_a_quadratic_and_its_derivatives_on_jittered_samples) {
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> jitter(-0.002, 0.002);
    std::vector<double> t;
    std::vector<Eigen::Vector3d> x;
    for (int k = 0; k < 300; ++k) {
        if (k >= 120 && k < 140) continue;  // a 0.2 s gap
        const double tk = 0.01 * k + jitter(rng);
        t.push_back(tk);
        x.emplace_back(1.0 + 2.0 * tk - 3.0 * tk * tk, -0.5 * tk * tk, 0.25 + tk);
    }
    const auto fits = localQuadraticFit(t, x, 0.1, 0.05);
    std::size_t linearFits = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        ASSERT_TRUE(fits[i].valid);
        const double tk = t[i];
        if (fits[i].linear) {
            // Ends of a stretch (session start/end, both sides of the gap): a
            // straight line through one-sided data, no curvature.
            ++linearFits;
            EXPECT_LT(std::min(fits[i].reachBeforeS, fits[i].reachAfterS), 0.025 + 1e-12);
            EXPECT_TRUE(fits[i].secondDerivative.isZero());
            EXPECT_LT((fits[i].value - x[i]).norm(), 3.0 * 0.1 * 0.1);  // |c2|·(half window)²
            continue;
        }
        EXPECT_TRUE(fits[i].value.isApprox(x[i], 1e-9));
        EXPECT_TRUE(fits[i].firstDerivative.isApprox(Eigen::Vector3d(2.0 - 6.0 * tk, -tk, 1.0), 1e-6));
        EXPECT_TRUE(fits[i].secondDerivative.isApprox(Eigen::Vector3d(-6.0, -1.0, 0.0), 1e-6));
    }
    // Only the few samples within a quarter window of the four stretch ends.
    EXPECT_GT(linearFits, 4U);
    EXPECT_LT(linearFits, 16U);
}

TEST(LocalQuadraticFit, does_not_mix_samples_across_a_long_gap) {
    // A step across a gap: each side is constant, so each side's fit must be exactly constant.
    std::vector<double> t;
    std::vector<Eigen::Vector3d> x;
    for (int k = 0; k < 50; ++k) {
        t.push_back(0.01 * k);
        x.emplace_back(0, 0, 0);
    }
    for (int k = 0; k < 50; ++k) {
        t.push_back(1.0 + 0.01 * k);
        x.emplace_back(1, 1, 1);
    }
    const auto fits = localQuadraticFit(t, x, 0.6, 0.1);
    EXPECT_TRUE(fits[49].value.isZero(1e-12));
    EXPECT_TRUE(fits[50].value.isApprox(Eigen::Vector3d(1, 1, 1), 1e-12));
    EXPECT_TRUE(fits[49].secondDerivative.isZero(1e-9));
}

TEST(LocalQuadraticFit, attenuates_white_noise_on_the_second_derivative) {
    std::mt19937 rng(32);
    std::normal_distribution<double> n(0.0, 1e-4);  // 0.1 mm position noise at 100 Hz
    std::vector<double> t;
    std::vector<Eigen::Vector3d> x;
    for (int k = 0; k < 2000; ++k) {
        t.push_back(0.01 * k);
        x.emplace_back(n(rng), n(rng), n(rng));
    }
    const auto fits = localQuadraticFit(t, x, 0.1, 0.05);
    double sum = 0.0;
    for (const auto& f : fits) sum += f.secondDerivative.squaredNorm();
    const double rms = std::sqrt(sum / (3.0 * static_cast<double>(fits.size())));
    // A raw second difference would give ~2.4 m/s² here.
    EXPECT_LT(rms, 0.05);
}

TEST(LocalQuadraticFit, a_range_of_samples_fits_bit_for_bit_as_the_whole_signal_does) {
    // The incremental live path (issue 9) refits ranges: jittered samples, a
    // long gap, a stretch of unusable samples; every range must give exactly
    // the fits of one call over the whole signal, and leave the rest alone.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> jitter(-0.002, 0.002);
    std::normal_distribution<double> noise(0.0, 1e-3);
    std::vector<double> t;
    std::vector<Eigen::Vector3d> x;
    for (int k = 0; k < 400; ++k) {
        const double tk = 0.01 * k + (k >= 200 ? 0.5 : 0.0) + jitter(rng);
        t.push_back(tk);
        x.emplace_back(std::sin(tk) + noise(rng), tk * tk + noise(rng), noise(rng));
    }
    std::unique_ptr<bool[]> usable(new bool[t.size()]);
    for (std::size_t k = 0; k < t.size(); ++k) usable[k] = !(k >= 120 && k < 135);
    const std::span<const bool> flags(usable.get(), t.size());
    const auto whole = localQuadraticFit(t, x, 0.2, 0.1, flags);
    for (const auto& [from, to] : std::vector<std::pair<std::size_t, std::size_t>>{
             {0, 1}, {0, 400}, {17, 18}, {110, 150}, {190, 215}, {399, 400}, {300, 1000}}) {
        std::vector<LocalFit> part(t.size());
        part[0].value = Eigen::Vector3d(7, 7, 7);  // outside most ranges: must stay
        localQuadraticFitRange(t, x, 0.2, 0.1, flags, from, to, part);
        for (std::size_t k = from; k < std::min<std::size_t>(to, t.size()); ++k) {
            ASSERT_EQ(part[k].valid, whole[k].valid) << k;
            ASSERT_EQ(part[k].linear, whole[k].linear) << k;
            ASSERT_EQ(part[k].value, whole[k].value) << k;
            ASSERT_EQ(part[k].firstDerivative, whole[k].firstDerivative) << k;
            ASSERT_EQ(part[k].secondDerivative, whole[k].secondDerivative) << k;
            ASSERT_EQ(part[k].reachBeforeS, whole[k].reachBeforeS) << k;
            ASSERT_EQ(part[k].reachAfterS, whole[k].reachAfterS) << k;
        }
        if (from > 0) {
            EXPECT_EQ(part[0].value, Eigen::Vector3d(7, 7, 7)) << from;
        }
    }
}
