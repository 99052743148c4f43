/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// Floating-point expansion arithmetic (Priest 1991, Shewchuk 1997): a number
// is held exactly as a sum of doubles of increasing magnitude whose bits do
// not overlap. Sums and products of expansions are exact as long as no
// operation overflows or underflows; predicates.cpp only calls this code on
// inputs whose exponent range rules both out.
//
// Expansion<N> has a capacity fixed at compile time, so that a determinant
// written with + - * gets stack buffers of exactly the size its worst case
// needs. Zero components are dropped as they appear, so the work done is
// proportional to the real length, usually a few components.
//
// This file must be compiled with -ffp-contract=off: a fused multiply-add
// would change the rounding the error-free transformations rely on.

#include <cmath>
#include <cstddef>
#include <utility>

namespace pcl_gamma
{
namespace detail
{

/** x + y == a + b exactly, x = fl(a + b) (Knuth's TwoSum). */
inline void
twoSum(double a, double b, double& x, double& y)
{
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

/** As twoSum, when |a| >= |b| or a == 0 (Dekker's FastTwoSum). */
inline void
fastTwoSum(double a, double b, double& x, double& y)
{
  x = a + b;
  y = b - (x - a);
}

/** a == hi + lo with hi, lo of at most 26 significant bits (Veltkamp's split). */
inline void
split(double a, double& hi, double& lo)
{
  const double c = 134217729.0 * a; // 2^27 + 1
  hi = c - (c - a);
  lo = a - hi;
}

/** x + y == a * b exactly, x = fl(a * b) (Dekker's TwoProduct). */
inline void
twoProduct(double a, double b, double& x, double& y)
{
  x = a * b;
  double ahi, alo, bhi, blo;
  split(a, ahi, alo);
  split(b, bhi, blo);
  y = alo * blo - (((x - ahi * bhi) - alo * bhi) - ahi * blo);
}

/** h = e + f; returns the length of h (capacity ne + nf). Merge by magnitude,
 * then a chain of TwoSums (Shewchuk's fast expansion sum, zero-eliminating). */
inline int
sumExpansions(const double* e, int ne, const double* f, int nf, double* h)
{
  if (ne == 0 || nf == 0) {
    const double* src = ne == 0 ? f : e;
    const int n = ne == 0 ? nf : ne;
    for (int i = 0; i < n; ++i)
      h[i] = src[i];
    return n;
  }
  int i = 0, j = 0, nh = 0;
  auto next = [&]() {
    if (j >= nf || (i < ne && std::fabs(e[i]) <= std::fabs(f[j])))
      return e[i++];
    return f[j++];
  };
  double q = next();
  while (i < ne || j < nf) {
    double x, y;
    twoSum(q, next(), x, y);
    if (y != 0.0)
      h[nh++] = y;
    q = x;
  }
  if (q != 0.0 || nh == 0)
    h[nh++] = q;
  if (nh == 1 && h[0] == 0.0)
    nh = 0;
  return nh;
}

/** h = e * b; returns the length of h (capacity 2 ne) (Shewchuk's scale
 * expansion, zero-eliminating). */
inline int
scaleExpansion(const double* e, int ne, double b, double* h)
{
  if (ne == 0 || b == 0.0)
    return 0;
  int nh = 0;
  double q, y;
  twoProduct(e[0], b, q, y);
  if (y != 0.0)
    h[nh++] = y;
  for (int i = 1; i < ne; ++i) {
    double p1, p0, s, t;
    twoProduct(e[i], b, p1, p0);
    twoSum(q, p0, s, t);
    if (t != 0.0)
      h[nh++] = t;
    fastTwoSum(p1, s, q, t);
    if (t != 0.0)
      h[nh++] = t;
  }
  if (q != 0.0)
    h[nh++] = q;
  return nh;
}

/** Shortens expansion e (length n, in place) to an equal one with no two
 * adjacent components (Shewchuk's Compress): a top-down pass accumulates from
 * the largest component, a bottom-up pass renormalises. Products and sums of
 * long expansions are compressed, which keeps the length near the number of
 * significant bits / 53 instead of the worst-case bound. Returns the length. */
inline int
compressExpansion(double* e, int n)
{
  if (n <= 1)
    return n;
  int bottom = n - 1;
  double q = e[bottom];
  for (int i = n - 2; i >= 0; --i) {
    double big, small;
    fastTwoSum(q, e[i], big, small);
    if (small != 0.0) {
      e[bottom--] = big;
      q = small;
    }
    else {
      q = big;
    }
  }
  e[bottom] = q;
  int top = 0;
  for (int i = bottom + 1; i < n; ++i) {
    double big, small;
    fastTwoSum(e[i], q, big, small);
    if (small != 0.0)
      e[top++] = small;
    q = big;
  }
  e[top++] = q;
  return top;
}

/** An exact number as an expansion of at most N doubles. */
template <int N>
struct Expansion
{
  double c[N];
  int n = 0;

  Expansion() = default;
  explicit Expansion(double a)
  {
    if (a != 0.0) {
      c[0] = a;
      n = 1;
    }
  }
  /** Sign of the exact value: that of the largest component. */
  int
  sign() const
  {
    return n == 0 ? 0 : (c[n - 1] > 0.0 ? 1 : -1);
  }
};

template <int N, int M>
inline Expansion<N + M>
operator+(const Expansion<N>& e, const Expansion<M>& f)
{
  Expansion<N + M> h;
  h.n = sumExpansions(e.c, e.n, f.c, f.n, h.c);
  if (h.n > 4)
    h.n = compressExpansion(h.c, h.n);
  return h;
}

template <int N>
inline Expansion<N>
operator-(const Expansion<N>& e)
{
  Expansion<N> h;
  h.n = e.n;
  for (int i = 0; i < e.n; ++i)
    h.c[i] = -e.c[i];
  return h;
}

template <int N, int M>
inline Expansion<N + M>
operator-(const Expansion<N>& e, const Expansion<M>& f)
{
  return e + (-f);
}

/** Exact product: the longer factor scaled by each component of the shorter,
 * summed. */
template <int N, int M>
inline Expansion<2 * N * M>
operator*(const Expansion<N>& e, const Expansion<M>& f)
{
  Expansion<2 * N * M> acc;
  const bool e_longer = e.n >= f.n;
  const double* longer = e_longer ? e.c : f.c;
  const int n_longer = e_longer ? e.n : f.n;
  const double* shorter = e_longer ? f.c : e.c;
  const int n_shorter = e_longer ? f.n : e.n;
  if (n_shorter == 0)
    return acc;
  acc.n = scaleExpansion(longer, n_longer, shorter[0], acc.c);
  if (n_shorter > 1) {
    // Accumulate in a second buffer and swap roles, copying only at the end.
    double scaled[2 * (N > M ? N : M)];
    double other[2 * N * M];
    double* cur = acc.c;
    double* nxt = other;
    int len = acc.n;
    for (int k = 1; k < n_shorter; ++k) {
      const int ns = scaleExpansion(longer, n_longer, shorter[k], scaled);
      len = sumExpansions(cur, len, scaled, ns, nxt);
      std::swap(cur, nxt);
    }
    if (cur != acc.c)
      for (int i = 0; i < len; ++i)
        acc.c[i] = cur[i];
    acc.n = len;
  }
  if (acc.n > 2)
    acc.n = compressExpansion(acc.c, acc.n);
  return acc;
}

} // namespace detail
} // namespace pcl_gamma
