#pragma once
// exp(x) for -708 <= x <= 0, inlined and branch-free, for the Gaussian kernel's exp(-q^2)
// (q < 3 inside the support; vectorised pair loops also evaluate it for candidates a few
// supports away, then discard the value). Outside the domain, NaN included, the result is
// meaningless but the computation stays defined (no undefined conversion or shift).
//
// Why not math::exp: the profile of the dam break (perf, 1 thread) put 45 % of the run time in
// glibc's exp and its errno wrapper, an out-of-line call per pair that also keeps the pair loops
// scalar. This version is a dozen fused multiply-adds the compiler can inline and vectorise.
//
// Method: x = -m ln2 + r with m = round(-x / ln2) and |r| <= ln2/2 (about); ln2 is split in
// two (Cody-Waite) so m ln2_hi is exact for m < 2^20. exp(r) is its Taylor polynomial of degree 13
// (truncation below r^14/14! < 5e-18, a twentieth of an ulp of 1), summed as its even and odd
// halves, each by Horner in r^2: two independent chains of six steps instead of one of thirteen
// (the dam-break step 1-3 % faster; same 2-ulp bound and monotonicity, tested), and 2^-m is built
// from its exponent bits (exact).
// Measured against std::exp on [-708, 0]: within 2 ulp (tests/smoothing/test_exp_nonpositive.cpp).
// The float version (the pair loops' mixed and float precision) is the same method with a
// degree-7 polynomial (truncation below r^8/8! < 5.2e-9, a twentieth of a float ulp of 1); its
// input is clamped to -87 so 2^-m stays a normal float, which only changes results below
// exp(-87) = 1.6e-38 (1e-34 of a kernel's peak).
#include "core/kokkos_compat.hpp"
#include "core/types.hpp"

#include <cstdint>
#include <cstring>

namespace capsph {

KOKKOS_FORCEINLINE_FUNCTION double exp_nonpositive(const double x) {
  constexpr double log2e = 1.44269504088896338700e+00;
  constexpr double ln2_hi = 6.93147180369123816490e-01;  // 0x3fe62e42fee00000: 21 zero bits
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  // Adding 1.5 * 2^52 rounds t to the nearest integer and leaves it in the low mantissa bits:
  // m without a double-to-int conversion (undefined for NaN, and a branch to guard it).
  constexpr double shifter = 6755399441055744.0;
  const double shifted = -x * log2e + shifter;
  const double m = shifted - shifter;
  std::uint64_t shifted_bits;
  std::memcpy(&shifted_bits, &shifted, sizeof shifted_bits);
  const double r = (x + m * ln2_hi) + m * ln2_lo;
  // Taylor coefficients 1/k!, even and odd halves by Horner in r^2 (two chains half as long).
  const double r2 = r * r;
  double e = 1.0 / 479001600.0;   // 1/12!
  e = e * r2 + 1.0 / 3628800.0;   // 1/10!
  e = e * r2 + 1.0 / 40320.0;     // 1/8!
  e = e * r2 + 1.0 / 720.0;       // 1/6!
  e = e * r2 + 1.0 / 24.0;        // 1/4!
  e = e * r2 + 0.5;               // 1/2!
  double o = 1.0 / 6227020800.0;  // 1/13!
  o = o * r2 + 1.0 / 39916800.0;  // 1/11!
  o = o * r2 + 1.0 / 362880.0;    // 1/9!
  o = o * r2 + 1.0 / 5040.0;      // 1/7!
  o = o * r2 + 1.0 / 120.0;       // 1/5!
  o = o * r2 + 1.0 / 6.0;         // 1/3!
  o = o * r2 + 1.0;
  const double p = (e * r2 + o * r) + 1.0;
  // 2^-m from its exponent bits (unsigned arithmetic: defined whatever the input). memcpy is
  // the defined way to reinterpret bits and compiles to a register move.
  const std::uint64_t bits = (1023u - (shifted_bits & 0xffffffffu)) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

KOKKOS_FORCEINLINE_FUNCTION float exp_nonpositive(const float x_in) {
  constexpr float log2e = 1.44269504f;
  constexpr float ln2_hi = 0.693145752f;  // 0x3f317200: 9 zero bits, m ln2_hi exact for m < 2^9
  constexpr float ln2_lo = 1.42860677e-6f;
  constexpr float shifter = 12582912.0f;  // 1.5 * 2^23
  const float x = x_in > -87.0f ? x_in : -87.0f;
  const float shifted = -x * log2e + shifter;
  const float m = shifted - shifter;
  std::uint32_t shifted_bits;
  std::memcpy(&shifted_bits, &shifted, sizeof shifted_bits);
  const float r = (x + m * ln2_hi) + m * ln2_lo;
  float p = 1.0f / 5040.0f;  // 1/7!
  p = p * r + 1.0f / 720.0f;
  p = p * r + 1.0f / 120.0f;
  p = p * r + 1.0f / 24.0f;
  p = p * r + 1.0f / 6.0f;
  p = p * r + 0.5f;
  p = p * r + 1.0f;
  p = p * r + 1.0f;
  const std::uint32_t bits = (127u - (shifted_bits & 0x3fffffu)) << 23;
  float scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

}  // namespace capsph
