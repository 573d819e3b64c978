// The AVX-512 version of the catalogue's momentum pair terms (full_stress_pair_terms.hpp). Built
// for AVX-512 F, VL and DQ by its target attribute and with -ffp-contract=off
// (solver/CMakeLists.txt); called only where the processor has them.
//
// Each line below is the operation of the scalar term (sim/pair_acceleration.hpp,
// physics/pair_terms.hpp, physics/full_stress_limache2012.hpp, physics/monaghan1992.hpp) in the
// order the scalar code performs it, lane by lane. Where Eigen evaluates an expression in an order
// of its own, the order is Eigen's: it rewrites s * (A * x) as (s * A) * x.
#include "sim/full_stress_pair_terms.hpp"

#include <immintrin.h>

#include <cstddef>

namespace particula {

static_assert(dim == 2, "the AVX-512 pair terms are written for 2D");
static_assert(sizeof(Vec) == 2 * sizeof(double) && sizeof(Mat) == 4 * sizeof(double),
              "Vec and Mat are read as packed doubles (Mat column-major)");

bool full_stress_pair_terms_avx512_available() {
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
         __builtin_cpu_supports("avx512dq");
}

namespace {

#define PAIR_TERMS_TARGET __attribute__((target("avx512f,avx512vl,avx512dq")))

// The lanes of pairs k0 .. k0 + 7 of a row of n, and their neighbours in idx: a lane past the
// row's end reads the row's first neighbour (its result is not stored).
PAIR_TERMS_TARGET inline __mmask8 lanes(const std::uint32_t* j, std::uint32_t k0, std::uint32_t n,
                                        std::uint32_t idx[8]) {
  for (std::uint32_t l = 0; l < 8; ++l) idx[l] = j[k0 + (k0 + l < n ? l : 0)];
  return n - k0 >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << (n - k0)) - 1u);
}

// x_ij folded into (-L/2, L/2] as PairList::nearest_image does: d - L above L/2, else d + L below
// -L/2 (the two are exclusive).
PAIR_TERMS_TARGET inline __m512d fold(__m512d d, double period) {
  if (period == 0.0) return d;
  const __m512d L = _mm512_set1_pd(period);
  const __mmask8 above = _mm512_cmp_pd_mask(d, _mm512_set1_pd(0.5 * period), _CMP_GT_OQ);
  const __mmask8 below = _mm512_cmp_pd_mask(d, _mm512_set1_pd(-0.5 * period), _CMP_LT_OQ);
  d = _mm512_mask_sub_pd(d, above, d, L);
  return _mm512_mask_add_pd(d, below & static_cast<__mmask8>(~above), d, L);
}

// The Vec (2 doubles) and the Mat (4 doubles, column-major; or any 4 doubles side by side) of the
// particles idx[0..7] of an array of them, one component per register across the eight lanes:
// eight row loads and a transpose, cheaper than a gather per component (a gather is eight loads of
// its own). (Helpers, not lambdas: a lambda does not inherit the target attribute; masked loads
// and broadcasts, not the cast and insert intrinsics, which GCC 12 warns about.)
PAIR_TERMS_TARGET inline const double* row(const double* base, std::size_t width, std::uint32_t j) {
  return base + width * static_cast<std::size_t>(j);
}

PAIR_TERMS_TARGET inline void load_vecs(const double* base, const std::uint32_t* idx, __m512d& c0, __m512d& c1) {
  // lo: the rows of lanes 0-3, one per 128-bit lane; hi: lanes 4-7
  __m512d lo = _mm512_maskz_loadu_pd(0x03, row(base, 2, idx[0]));
  __m512d hi = _mm512_maskz_loadu_pd(0x03, row(base, 2, idx[4]));
  for (int l = 1; l < 4; ++l) {
    const __mmask8 lane = static_cast<__mmask8>(0x03u << (2 * l));
    lo = _mm512_mask_broadcast_f64x2(lo, lane, _mm_loadu_pd(row(base, 2, idx[l])));
    hi = _mm512_mask_broadcast_f64x2(hi, lane, _mm_loadu_pd(row(base, 2, idx[l + 4])));
  }
  c0 = _mm512_permutex2var_pd(lo, _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14), hi);
  c1 = _mm512_permutex2var_pd(lo, _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15), hi);
}

// The rows of particles j (low half) and k (high half).
PAIR_TERMS_TARGET inline __m512d mat_rows(const double* base, std::uint32_t j, std::uint32_t k) {
  return _mm512_mask_broadcast_f64x4(_mm512_maskz_loadu_pd(0x0F, row(base, 4, j)), 0xF0, _mm256_loadu_pd(row(base, 4, k)));
}

PAIR_TERMS_TARGET inline void load_mats(const double* base, const std::uint32_t* idx, __m512d c[4]) {
  const __m512d a = mat_rows(base, idx[0], idx[4]), b = mat_rows(base, idx[1], idx[5]);
  const __m512d e = mat_rows(base, idx[2], idx[6]), d = mat_rows(base, idx[3], idx[7]);
  // a, b, e, d hold lanes (0, 4), (1, 5), (2, 6), (3, 7). ab0 = (a0 b0 a4 b4 a1 b1 a5 b5) and ab2 the
  // same for components 2 and 3; then component c of lanes 0-7 is (a_c b_c e_c d_c a'_c b'_c e'_c d'_c).
  const __m512i pair01 = _mm512_setr_epi64(0, 8, 4, 12, 1, 9, 5, 13), pair23 = _mm512_setr_epi64(2, 10, 6, 14, 3, 11, 7, 15);
  const __m512d ab0 = _mm512_permutex2var_pd(a, pair01, b), ed0 = _mm512_permutex2var_pd(e, pair01, d);
  const __m512d ab2 = _mm512_permutex2var_pd(a, pair23, b), ed2 = _mm512_permutex2var_pd(e, pair23, d);
  const __m512i even = _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11), odd = _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15);
  c[0] = _mm512_permutex2var_pd(ab0, even, ed0);
  c[1] = _mm512_permutex2var_pd(ab0, odd, ed0);
  c[2] = _mm512_permutex2var_pd(ab2, even, ed2);
  c[3] = _mm512_permutex2var_pd(ab2, odd, ed2);
}

}  // namespace

PAIR_TERMS_TARGET void full_stress_pair_terms_avx512(const FullStressRow& r, const std::uint32_t* j,
                                                     const double* f, std::uint32_t n, double* ax,
                                                     double* ay) {
  const __m512d eta2 = _mm512_set1_pd(r.eta2);
  const __m512d two_mu = _mm512_set1_pd(r.two_mu);
  const __m512d stabilisation = _mm512_set1_pd(r.stabilisation);
  const __m512d av_h = _mm512_set1_pd(r.av_h);
  const __m512d minus_alpha_cs = _mm512_set1_pd(r.minus_alpha_cs);
  const __m512d beta = _mm512_set1_pd(r.beta);
  const __m512d one = _mm512_set1_pd(1.0), two = _mm512_set1_pd(2.0), half = _mm512_set1_pd(0.5);
  const __m512d sign = _mm512_set1_pd(-0.0);
  const __m512d xi0 = _mm512_set1_pd(r.xi[0]), xi1 = _mm512_set1_pd(r.xi[1]);
  const __m512d vi0 = _mm512_set1_pd(r.vi[0]), vi1 = _mm512_set1_pd(r.vi[1]);
  const __m512d rho_i = _mm512_set1_pd(r.rho_i), inv_rho_i = _mm512_set1_pd(r.inv_rho_i);
  const __m512d p_rho_i = _mm512_set1_pd(r.p_rho_i);
  // column-major: (0,0), (1,0), (0,1), (1,1)
  const __m512d ti00 = _mm512_set1_pd(r.tau_i(0, 0)), ti10 = _mm512_set1_pd(r.tau_i(1, 0));
  const __m512d ti01 = _mm512_set1_pd(r.tau_i(0, 1)), ti11 = _mm512_set1_pd(r.tau_i(1, 1));
  const __m512d gi00 = _mm512_set1_pd(r.grad_v_i(0, 0)), gi10 = _mm512_set1_pd(r.grad_v_i(1, 0));
  const __m512d gi01 = _mm512_set1_pd(r.grad_v_i(0, 1)), gi11 = _mm512_set1_pd(r.grad_v_i(1, 1));
  const double* x = r.x->data();
  const double* v = r.v->data();
  const double* tau = r.tau->data();
  const double* grad_v = r.grad_v->data();
  const double* scalars = r.scalars;
  const bool periodic = r.periodic;
  const double period0 = r.period[0], period1 = r.period[1];

  for (std::uint32_t k0 = 0; k0 < n; k0 += 8) {
    std::uint32_t idx[8];
    const __mmask8 k = lanes(j, k0, n, idx);

    // x_ij = x_i - x_j (nearest image), grad_i W = f x_ij
    __m512d xj0, xj1;
    load_vecs(x, idx, xj0, xj1);
    __m512d x0 = _mm512_sub_pd(xi0, xj0);
    __m512d x1 = _mm512_sub_pd(xi1, xj1);
    if (periodic) {
      x0 = fold(x0, period0);
      x1 = fold(x1, period1);
    }
    const __m512d fk = _mm512_maskz_loadu_pd(k, f + k0);
    const __m512d g0 = _mm512_mul_pd(fk, x0);
    const __m512d g1 = _mm512_mul_pd(fk, x1);

    // pair_geometry: inv_r2 = 1 / (|x|^2 + eta^2), mrr = m_j / (rho_i rho_j),
    // morris = 2 mu mrr (x . grad W) inv_r2
    const __m512d r2 = _mm512_add_pd(_mm512_mul_pd(x0, x0), _mm512_mul_pd(x1, x1));
    const __m512d inv_r2 = _mm512_div_pd(one, _mm512_add_pd(r2, eta2));
    // m_j, rho_j, 1/rho_j, p_j/rho_j
    __m512d sj[4];
    load_mats(scalars, idx, sj);
    const __m512d m = sj[0], rho_j = sj[1], inv_rho_j = sj[2], p_rho_j = sj[3];
    const __m512d mrr = _mm512_mul_pd(_mm512_mul_pd(m, inv_rho_i), inv_rho_j);
    const __m512d xg = _mm512_add_pd(_mm512_mul_pd(x0, g0), _mm512_mul_pd(x1, g1));
    const __m512d morris = _mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(two_mu, mrr), xg), inv_r2);

    // pressure_along: -(m_j ((p_i/rho_i)(1/rho_j) + (p_j/rho_j)(1/rho_i)))
    __m512d along = _mm512_xor_pd(
        sign, _mm512_mul_pd(m, _mm512_add_pd(_mm512_mul_pd(p_rho_i, inv_rho_j), _mm512_mul_pd(p_rho_j, inv_rho_i))));

    // Eq. (17): (mrr (tau_i + tau_j)) . grad W
    __m512d tj[4];
    load_mats(tau, idx, tj);
    const __m512d t00 = _mm512_mul_pd(mrr, _mm512_add_pd(ti00, tj[0]));
    const __m512d t10 = _mm512_mul_pd(mrr, _mm512_add_pd(ti10, tj[1]));
    const __m512d t01 = _mm512_mul_pd(mrr, _mm512_add_pd(ti01, tj[2]));
    const __m512d t11 = _mm512_mul_pd(mrr, _mm512_add_pd(ti11, tj[3]));
    __m512d a0 = _mm512_add_pd(_mm512_mul_pd(t00, g0), _mm512_mul_pd(t01, g1));
    __m512d a1 = _mm512_add_pd(_mm512_mul_pd(t10, g0), _mm512_mul_pd(t11, g1));

    // the stabilisation: d = (v_i - v_j) - (0.5 (grad v_i + grad v_j)) . x_ij, a += (c morris) d
    __m512d vj0, vj1, gj[4];
    load_vecs(v, idx, vj0, vj1);
    load_mats(grad_v, idx, gj);
    const __m512d s00 = _mm512_mul_pd(half, _mm512_add_pd(gi00, gj[0]));
    const __m512d s10 = _mm512_mul_pd(half, _mm512_add_pd(gi10, gj[1]));
    const __m512d s01 = _mm512_mul_pd(half, _mm512_add_pd(gi01, gj[2]));
    const __m512d s11 = _mm512_mul_pd(half, _mm512_add_pd(gi11, gj[3]));
    const __m512d dv0 = _mm512_sub_pd(vi0, vj0), dv1 = _mm512_sub_pd(vi1, vj1);
    const __m512d d0 = _mm512_sub_pd(dv0, _mm512_add_pd(_mm512_mul_pd(s00, x0), _mm512_mul_pd(s01, x1)));
    const __m512d d1 = _mm512_sub_pd(dv1, _mm512_add_pd(_mm512_mul_pd(s10, x0), _mm512_mul_pd(s11, x1)));
    const __m512d cm = _mm512_mul_pd(stabilisation, morris);
    a0 = _mm512_add_pd(a0, _mm512_mul_pd(cm, d0));
    a1 = _mm512_add_pd(a1, _mm512_mul_pd(cm, d1));

    // Monaghan: for v_ij . x_ij < 0, along -= m_j Pi_ij,
    // Pi_ij = (-alpha c mu_ij + beta mu_ij^2) 2 / (rho_i + rho_j), mu_ij = h (v_ij . x_ij) inv_r2
    const __m512d vx = _mm512_add_pd(_mm512_mul_pd(dv0, x0), _mm512_mul_pd(dv1, x1));
    const __m512d mu_ij = _mm512_mul_pd(_mm512_mul_pd(av_h, vx), inv_r2);
    const __m512d pi = _mm512_div_pd(
        _mm512_mul_pd(_mm512_add_pd(_mm512_mul_pd(minus_alpha_cs, mu_ij), _mm512_mul_pd(_mm512_mul_pd(beta, mu_ij), mu_ij)),
                      two),
        _mm512_add_pd(rho_i, rho_j));
    const __mmask8 approaching = _mm512_cmp_pd_mask(vx, _mm512_setzero_pd(), _CMP_LT_OQ);
    along = _mm512_mask_sub_pd(along, approaching, along, _mm512_mul_pd(m, pi));

    // a + along grad W
    _mm512_mask_storeu_pd(ax + k0, k, _mm512_add_pd(a0, _mm512_mul_pd(along, g0)));
    _mm512_mask_storeu_pd(ay + k0, k, _mm512_add_pd(a1, _mm512_mul_pd(along, g1)));
  }
}

#undef PAIR_TERMS_TARGET

}  // namespace particula
