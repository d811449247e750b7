#pragma once
// The inner loops of the SARN online step (reservoir eq. 1-2, RLS eq. 4-6), on raw column-major
// arrays, each with a fixed order of floating-point operations:
//
//   Dot(a, b)               = (s_0 + s_1) + (s_2 + s_3),  s_l = sum_{i = l mod 4} a_i b_i
//                             (four partial sums, each in ascending i; the n mod 4 tail goes
//                             to s_0)
//   Trace(P)                = the same four-way sum of the diagonal P_ii
//   SymMatVec(P, r)_i       = sum_j P_ij r_j, summed in ascending j (P symmetric, N x N)
//   SymRank1Downdate(P, g)  : P_ij <- s (P_ij - g_i g_j), or P_ij - g_i g_j when s = 1
//   DowndateMatVec(P, g, r) : the two above in one sweep over P (downdate, then P r)
//   CsrMatVec(W, r)_i       = sum_{j in row i} W_ij r_j, summed in ascending j (sparse W)
//   LeakyTanh               : x_i <- x_i + leak_i (pre_i - x_i),  r_i = tanh(a_i x_i + b_i)
//
// tanh(v) = sign(v) (1 - e) / (1 + e) with e = exp(-2 |v|) in [e^-40, 1] (|v| >= 20 gives +-1):
// exp by range reduction to [-ln 2 / 2, ln 2 / 2] and its Taylor series to degree 13, absolute
// error of tanh below 4.5e-16, 4 ulp of 1 (checked against std::tanh in kernels_test.cc; std::exp
// in the same formula gives 2 ulp).
//
// SymRank1Downdate keeps a symmetric P exactly symmetric (g_i g_j == g_j g_i in IEEE arithmetic),
// so P r needs no re-symmetrization and the RLS readout (rls.h) updates P with one rank-1 term.
//
// Every element's result is the same sequence of IEEE operations whatever the vector width, so
// the results do not depend on the instruction set: the kernels exist in a baseline build (SSE2,
// any x86-64) and, where the compiler supports it, an AVX2 build without FMA (no contraction of
// a * b + c), chosen once at run time by CPU detection. Both give bit-identical results
// (kernels_test.cc checks it); ForceSimd(SimdLevel::kBaseline) pins the baseline.
// Nothing allocates.
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace sarnwalk::reservoir::kernels {

// column length of a padded N x N matrix: N rounded up to a multiple of 4 (the padding rows are
// kept zero), so that every column starts on a 32-byte boundary and has no loop tail.
constexpr int PaddedRows(int n) { return (n + 3) / 4 * 4; }

// std::allocator with 64-byte alignment (one cache line).
template <class T>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U>&) {}  // NOLINT: allocator rebinding
  T* allocate(std::size_t count) {
    return static_cast<T*>(::operator new (count * sizeof(T), std::align_val_t{64}));
  }
  void deallocate(T* p, std::size_t) { ::operator delete (p, std::align_val_t{64}); }
  template <class U>
  bool operator==(const AlignedAllocator<U>&) const {
    return true;
  }
};
template <class T>
using AlignedVector = std::vector<T, AlignedAllocator<T>>;

enum class SimdLevel { kBaseline, kAvx2, kCount };

// the level in use (kAvx2 on a CPU that has AVX2, unless forced).
SimdLevel ActiveSimd();
// uses `level` from now on if the CPU supports it; returns the level in use. Not thread-safe:
// for tests and benchmarks, before any work starts.
SimdLevel ForceSimd(SimdLevel level);
// "baseline" or "avx2".
const char* SimdName(SimdLevel level);

// The matrices below are column-major n x n with leading dimension ld = PaddedRows(n): rows n..ld-1
// of every column, and entries n..ld-1 of the vectors of length ld, are zero.

// a . b of length n, four-way partial sums as above.
double Dot(const double* a, const double* b, int n);
// true when every x_i (i < n) is finite.
bool AllFinite(const double* x, int n);
// trace of the n x n matrix p (leading dimension ld), four-way partial sums.
double Trace(const double* p, int n, int ld);
// out = P r (out: ld entries) for a symmetric P; out must not alias p or r.
void SymMatVec(const double* p, const double* r, double* out, int n, int ld);
// P <- scale (P - g g^T), g of length ld (scale == 1: no multiplication).
void SymRank1Downdate(double* p, const double* g, double scale, int n, int ld);
// SymRank1Downdate(p, g, scale) and then SymMatVec(p, r, out) in one sweep over P, with the
// same results bit for bit.
void DowndateMatVec(double* p, const double* g, double scale, const double* r, double* out, int n,
                    int ld);
// the RLS gain and weight step: g_i = pr_i c, W_io <- W_io - e_o (g_i c), i < n, o < m, for
// W column-major n x m (c = 1 / sqrt(lambda + r^T P r)).
void GainAndWeights(const double* pr, double c, const double* e, int m, double* w, double* g,
                    int n);
// out_i = sum_k values[k] r[cols[k]] for k in [row_start[i], row_start[i + 1]), i < rows.
void CsrMatVec(const std::int32_t* row_start, const std::int32_t* cols, const double* values,
               const double* r, double* out, int rows);
// x_i += leak_i (pre_i - x_i), then r_i = tanh(a_i x_i + b_i), i < n (arrays must not alias).
void LeakyTanh(const double* pre, const double* leak, const double* a, const double* b, double* x,
               double* r, int n);

}  // namespace sarnwalk::reservoir::kernels
