//! `M = L D L^T` of a symmetric positive-definite matrix over any
//! [`Scalar`], for the forward dynamics and the inverse mass matrix: an
//! unrolled factorisation when traced, `n^3 / 6` multiplications and `n`
//! divisions (one reciprocal per pivot), then solves and the inverse from
//! the factors.
//!
//! The pivots run from the last index to the first: this is the
//! factorisation of `P M P`, `P` the reversal of the indices, so
//! `M = U D U^T` with `U` unit upper triangular. This is Featherstone's
//! `L^T D L` order (RBDA §6.5). For a chain, the tip's entries are the
//! shortest expressions of `M` (the tip's inertia alone, often a constant),
//! so in generated code the chain of dependent divisions starts from them
//! rather than from `M_00`, which depends on every joint.
//!
//! Matrices are row-major slices of `n * n` entries, all in the reversed
//! order through `at` and `set`. [`factor`] reads the lower triangle
//! (of `P M P`) and leaves the unit lower factor `L` below the diagonal,
//! the pivots `d_j` on it, and their reciprocals `1 / d_j` in a slice of
//! their own (so that everything after the factorisation multiplies).
//! In `M`'s own indices, joint `k`'s pivot sits on the slice's diagonal at
//! `(k, k)`, and `reciprocals[j]` belongs to the `j`-th pivot, joint
//! `n - 1 - j`. Entries outside the slices read as zero and writes there
//! are dropped: nothing panics.

use crate::Scalar;

/// The slice index of entry `(i, j)` of `P M P`: `M[n-1-i][n-1-j]`
/// (`None` outside).
#[inline(always)]
fn index(n: usize, i: usize, j: usize) -> Option<usize> {
    Some(reversed(n, i)? * n + reversed(n, j)?)
}

/// `n - 1 - i` (`None` for `i >= n`).
#[inline(always)]
fn reversed(n: usize, i: usize) -> Option<usize> {
    n.checked_sub(1)?.checked_sub(i)
}

/// Entry `(i, j)` of `P M P`, zero outside.
#[inline(always)]
fn at<S: Scalar>(m: &[S], n: usize, i: usize, j: usize) -> S {
    index(n, i, j).and_then(|k| m.get(k)).copied().unwrap_or_else(S::zero)
}

/// Entry `(i, j)` of `P M P` `= value`, dropped outside.
#[inline(always)]
fn set<S: Scalar>(m: &mut [S], n: usize, i: usize, j: usize, value: S) {
    if let Some(entry) = index(n, i, j).and_then(|k| m.get_mut(k)) {
        *entry = value;
    }
}

/// Factors `m` in place, the reciprocal pivots into `reciprocals` (see the
/// module documentation): column by column, `d_j = m_jj - sum_k L_jk^2 d_k`
/// and `L_ij = (m_ij - sum_k L_ik L_jk d_k) / d_j` for `k < j`, the
/// products `L_jk d_k` formed once per column (kept in the upper
/// triangle, which the factorisation overwrites).
pub fn factor<S: Scalar>(m: &mut [S], n: usize, reciprocals: &mut [S]) {
    for j in 0..n {
        // y_k = L_jk d_k into m[k][j], then d_j.
        let mut pivot = at(m, n, j, j);
        for k in 0..j {
            let l_jk = at(m, n, j, k);
            let y = l_jk * at(m, n, k, k);
            set(m, n, k, j, y);
            pivot -= l_jk * y;
        }
        set(m, n, j, j, pivot);
        let reciprocal = S::one() / pivot;
        if let Some(r) = reciprocals.get_mut(j) {
            *r = reciprocal;
        }
        for i in j + 1..n {
            let mut sum = at(m, n, i, j);
            for k in 0..j {
                sum -= at(m, n, i, k) * at(m, n, k, j);
            }
            set(m, n, i, j, sum * reciprocal);
        }
    }
}

/// Solves `M x = b` in place (`b` becomes `x`), from [`factor`]: `P b`
/// and `P x` are read and written through the reversed indices, so the
/// solve is that of `L D L^T`.
pub fn solve<S: Scalar>(ldl: &[S], reciprocals: &[S], n: usize, b: &mut [S]) {
    let get =
        |b: &[S], i: usize| reversed(n, i).and_then(|i| b.get(i)).copied().unwrap_or_else(S::zero);
    let put = |b: &mut [S], i: usize, value: S| {
        if let Some(entry) = reversed(n, i).and_then(|i| b.get_mut(i)) {
            *entry = value;
        }
    };
    // L z = b, then w = D^-1 z, then L^T x = w.
    for i in 0..n {
        let mut z = get(b, i);
        for k in 0..i {
            z -= at(ldl, n, i, k) * get(b, k);
        }
        put(b, i, z);
    }
    for (i, &r) in reciprocals.iter().enumerate().take(n) {
        let w = get(b, i) * r;
        put(b, i, w);
    }
    for i in (0..n).rev() {
        let mut x = get(b, i);
        for k in i + 1..n {
            x -= at(ldl, n, k, i) * get(b, k);
        }
        put(b, i, x);
    }
}

/// `M^-1` into `inverse` (full, symmetric), from [`factor`]: `(P M P)^-1 =
/// L^-T D^-1 L^-1` written through the reversed indices is `M^-1`
/// (`P^-1 = P`); `inverse` may not be `ldl`.
pub fn inverse<S: Scalar>(ldl: &[S], reciprocals: &[S], n: usize, inverse: &mut [S]) {
    let reciprocal = |k: usize| reciprocals.get(k).copied().unwrap_or_else(S::zero);
    // X = L^-1, unit lower triangular, into the lower triangle of `inverse`:
    // X_ij = -L_ij - sum_{j < k < i} L_ik X_kj.
    for j in 0..n {
        for i in j + 1..n {
            let mut x = -at(ldl, n, i, j);
            for k in j + 1..i {
                x -= at(ldl, n, i, k) * at(inverse, n, k, j);
            }
            set(inverse, n, i, j, x);
        }
    }
    // (M^-1)_ij = sum_{k >= max(i, j)} X_ki (1/d_k) X_kj (X_kk = 1), upper
    // triangle first (it reads only the strict lower one), then mirrored.
    for i in 0..n {
        for j in i..n {
            let x_ji = if j == i { S::one() } else { at(inverse, n, j, i) };
            let mut sum = x_ji * reciprocal(j);
            for k in j + 1..n {
                let x_ki = if k == i { S::one() } else { at(inverse, n, k, i) };
                sum += x_ki * reciprocal(k) * at(inverse, n, k, j);
            }
            set(inverse, n, i, j, sum);
        }
    }
    for i in 0..n {
        for j in 0..i {
            let upper = at(inverse, n, j, i);
            set(inverse, n, i, j, upper);
        }
    }
}
