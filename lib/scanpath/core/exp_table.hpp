#pragma once
// exp_table: e^x for hot loops (bend-detect's neighbourhood weights). About three times faster
// than the C library's, and the same bits on every machine: a fixed sequence of IEEE
// operations (the build turns off FMA contraction), where glibc picks an FMA or a plain variant
// by CPU. Tang's method: x = (64 k + j) ln2/64 + r with |r| <= ln2/128, so e^x =
// 2^k 2^(j/64) e^r, with e^r from its Taylor polynomial of degree 5 (truncation < 4e-17
// relative). Within 2 ulp of the true value (the unit tests check it against std::exp).
#include <cmath>
#include <cstdint>
#include <cstring>

namespace scanpath {

namespace detail {
// 2^(j/64), j = 0..63, correctly rounded (computed with Python's decimal module, 60 digits)
inline constexpr double kExp2Table[64] = {
    0x1.0000000000000p+0, 0x1.02c9a3e778061p+0, 0x1.059b0d3158574p+0, 0x1.0874518759bc8p+0,
    0x1.0b5586cf9890fp+0, 0x1.0e3ec32d3d1a2p+0, 0x1.11301d0125b51p+0, 0x1.1429aaea92de0p+0,
    0x1.172b83c7d517bp+0, 0x1.1a35beb6fcb75p+0, 0x1.1d4873168b9aap+0, 0x1.2063b88628cd6p+0,
    0x1.2387a6e756238p+0, 0x1.26b4565e27cddp+0, 0x1.29e9df51fdee1p+0, 0x1.2d285a6e4030bp+0,
    0x1.306fe0a31b715p+0, 0x1.33c08b26416ffp+0, 0x1.371a7373aa9cbp+0, 0x1.3a7db34e59ff7p+0,
    0x1.3dea64c123422p+0, 0x1.4160a21f72e2ap+0, 0x1.44e086061892dp+0, 0x1.486a2b5c13cd0p+0,
    0x1.4bfdad5362a27p+0, 0x1.4f9b2769d2ca7p+0, 0x1.5342b569d4f82p+0, 0x1.56f4736b527dap+0,
    0x1.5ab07dd485429p+0, 0x1.5e76f15ad2148p+0, 0x1.6247eb03a5585p+0, 0x1.6623882552225p+0,
    0x1.6a09e667f3bcdp+0, 0x1.6dfb23c651a2fp+0, 0x1.71f75e8ec5f74p+0, 0x1.75feb564267c9p+0,
    0x1.7a11473eb0187p+0, 0x1.7e2f336cf4e62p+0, 0x1.82589994cce13p+0, 0x1.868d99b4492edp+0,
    0x1.8ace5422aa0dbp+0, 0x1.8f1ae99157736p+0, 0x1.93737b0cdc5e5p+0, 0x1.97d829fde4e50p+0,
    0x1.9c49182a3f090p+0, 0x1.a0c667b5de565p+0, 0x1.a5503b23e255dp+0, 0x1.a9e6b5579fdbfp+0,
    0x1.ae89f995ad3adp+0, 0x1.b33a2b84f15fbp+0, 0x1.b7f76f2fb5e47p+0, 0x1.bcc1e904bc1d2p+0,
    0x1.c199bdd85529cp+0, 0x1.c67f12e57d14bp+0, 0x1.cb720dcef9069p+0, 0x1.d072d4a07897cp+0,
    0x1.d5818dcfba487p+0, 0x1.da9e603db3285p+0, 0x1.dfc97337b9b5fp+0, 0x1.e502ee78b3ff6p+0,
    0x1.ea4afa2a490dap+0, 0x1.efa1bee615a27p+0, 0x1.f50765b6e4540p+0, 0x1.fa7c1819e90d8p+0,
};
} // namespace detail

inline double exp_table(double x) {
    // outside (-708, 709): subnormal results, 0, overflow and NaN from the C library
    if (!(x > -708.0 && x < 709.0))
        return std::exp(x);
    constexpr double kInvLn2N = 0x1.71547652b82fep+6; // 64 / ln 2
    constexpr double kLn2HiN = 0x1.62e42p-7;          // ln2 / 64 to 21 bits: kd * hi is exact
    constexpr double kLn2LoN = 0x1.fdf473de6af28p-28; // ln2 / 64 - hi
    constexpr double kShift = 0x1.8p52;               // adding it rounds to an integer
    const double kd = (x * kInvLn2N + kShift) - kShift;
    const double r = (x - kd * kLn2HiN) - kd * kLn2LoN;
    const auto ki = static_cast<std::int64_t>(kd);
    const auto j = static_cast<int>(ki & 63);
    const std::int64_t k = (ki - j) / 64;
    // e^r - 1; the coefficients 1/6, 1/24, 1/120 as literals (CGAL's -frounding-math keeps the
    // compiler from folding 1.0 / 6)
    constexpr double c3 = 0x1.5555555555555p-3, c4 = 0x1.5555555555555p-5,
                     c5 = 0x1.1111111111111p-7;
    const double p = r + r * r * (0.5 + r * (c3 + r * (c4 + r * c5)));
    const double s = detail::kExp2Table[j];
    const std::uint64_t bits = static_cast<std::uint64_t>(k + 1023) << 52;
    double two_k;
    std::memcpy(&two_k, &bits, sizeof two_k);
    return (s + s * p) * two_k;
}

} // namespace scanpath
