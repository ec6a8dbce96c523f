//! Physical validity of an inertia matrix about the centre of mass.

use nalgebra::SymmetricEigen;

use crate::model::Inertia;

/// Relative tolerance of the checks, so that exactly degenerate bodies (a
/// point mass, a thin rod, a flat plate) pass despite rounding.
pub(crate) const TOLERANCE: f64 = 1e-12;

/// One of the triangle inequalities `a + b >= c` between the three diagonal
/// entries `[xx, yy, zz]` (or the three principal moments, in the same
/// places).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Triangle {
    /// `xx + yy >= zz`
    XyZ,
    /// `xx + zz >= yy`
    XzY,
    /// `yy + zz >= xx`
    YzX,
}

impl Triangle {
    /// Every inequality, in the order they are checked.
    pub(crate) const ALL: [Triangle; 3] = [Triangle::XyZ, Triangle::XzY, Triangle::YzX];

    /// `(a, b, c)` of the inequality `a + b >= c`, picked from the three
    /// values (entries, moments or their names) `[x, y, z]`.
    pub(crate) fn pick<T>(self, [x, y, z]: [T; 3]) -> (T, T, T) {
        match self {
            Triangle::XyZ => (x, y, z),
            Triangle::XzY => (x, z, y),
            Triangle::YzX => (y, z, x),
        }
    }
}

/// Why an inertia is not that of a rigid body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum InertiaProblem {
    /// An eigenvalue is negative; `moments` ascending.
    NotPsd { moments: [f64; 3] },
    /// The diagonal entries break the inequality `which`.
    Triangle { which: Triangle },
    /// The principal moments (ascending) break the inequality `which`; only
    /// possible with off-diagonal terms.
    PrincipalTriangle { moments: [f64; 3], which: Triangle },
    /// The principal moments could not be computed (an entry not finite,
    /// or no convergence): rejected rather than let through unchecked.
    NoPrincipalMoments,
}

/// Checks, in order: positive semi-definite, the triangle inequalities of
/// the diagonal entries (as written in the file), then those of the
/// principal moments (which the diagonal ones imply only for a diagonal
/// matrix). An inertia whose principal moments cannot be computed (an
/// entry not finite, or no convergence) is rejected as
/// [`InertiaProblem::NoPrincipalMoments`].
pub(crate) fn check(i: &Inertia) -> Result<(), InertiaProblem> {
    let scale = [i.xx, i.yy, i.zz, i.xy, i.xz, i.yz].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if scale == 0.0 {
        return Ok(());
    }
    let tol = TOLERANCE * scale;
    let moments = principal_moments(i).ok_or(InertiaProblem::NoPrincipalMoments)?;
    let [smallest, _, _] = moments;
    if smallest < -tol {
        return Err(InertiaProblem::NotPsd { moments });
    }
    for which in Triangle::ALL {
        let (a, b, c) = which.pick([i.xx, i.yy, i.zz]);
        if a + b - c < -tol {
            return Err(InertiaProblem::Triangle { which });
        }
    }
    for which in Triangle::ALL {
        let (a, b, c) = which.pick(moments);
        if a + b - c < -tol {
            return Err(InertiaProblem::PrincipalTriangle { moments, which });
        }
    }
    Ok(())
}

/// Most iterations of nalgebra's symmetric QR algorithm. A 3×3 matrix
/// takes a handful (the Wilkinson shift converges cubically); the cap only
/// keeps a pathological case from looping.
const MAX_ITERATIONS: usize = 100;

/// The principal moments (eigenvalues of the inertia matrix), ascending,
/// accurate to a few ulps of the largest entry; `None` if an entry is not
/// finite or nalgebra's iteration does not converge within
/// [`MAX_ITERATIONS`]. Never panics: nalgebra would only on a NaN it
/// computes from a non-finite entry, and those are turned away first.
fn principal_moments(i: &Inertia) -> Option<[f64; 3]> {
    if ![i.xx, i.yy, i.zz, i.xy, i.xz, i.yz].iter().all(|v| v.is_finite()) {
        return None;
    }
    let eigen = SymmetricEigen::try_new(i.matrix(), f64::EPSILON, MAX_ITERATIONS)?;
    let mut moments: [f64; 3] = eigen.eigenvalues.into();
    moments.sort_unstable_by(f64::total_cmp);
    Some(moments)
}

#[cfg(test)]
mod tests {
    use super::*;
    use robodyn_testkit::{rotated_inertia, Rng};

    /// `R diag(moments) R^T` (the test kit builds the robodyn crate's own
    /// `Inertia`, a distinct type in this crate's unit tests).
    fn rotated(moments: [f64; 3], rng: &mut Rng) -> Inertia {
        let t = rotated_inertia(moments, &rng.rotation());
        Inertia { xx: t.xx, yy: t.yy, zz: t.zz, xy: t.xy, xz: t.xz, yz: t.yz }
    }

    #[test]
    fn principal_moments_of_rotated_diagonals() {
        let mut rng = Rng::new(7);
        for k in 0..2000 {
            let mut moments =
                [rng.uniform(-1.0, 1.0), rng.uniform(0.0, 2.0), rng.uniform(0.0, 3.0)];
            // negative (not a body), repeated (an axis of symmetry) and zero (a rod) moments too
            if k % 3 == 0 {
                moments[1] = moments[0];
            }
            if k % 5 == 0 {
                moments[2] = 0.0;
            }
            let i = rotated(moments, &mut rng);
            let got = principal_moments(&i).expect("converges");
            moments.sort_unstable_by(f64::total_cmp);
            // the rotation itself rounds by a few ulps of the largest entry
            let scale = i.matrix().amax();
            for (g, m) in got.iter().zip(moments) {
                assert!((g - m).abs() <= 64.0 * f64::EPSILON * scale, "{moments:?}: {got:?}");
            }
        }
    }

    #[test]
    fn non_finite_entries_are_rejected_not_panicked_on() {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let i = Inertia { xx: 1.0, yy: 1.0, zz: 1.0, xy: bad, ..Inertia::default() };
            assert_eq!(principal_moments(&i), None);
            assert_eq!(check(&i), Err(InertiaProblem::NoPrincipalMoments));
        }
    }
}
