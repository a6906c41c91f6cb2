//! The boundary between user coordinates and the exact predicates.

use glam::DVec2;

/// The smallest non-zero magnitude a coordinate may have: `2^-142`.
///
/// Why this bound: differences of such coordinates are multiples of
/// `2^-194`, and the degree-4 products inside `incircle`, together with the
/// rounding-error terms of the adaptive expansions (another factor `2^-106`
/// or so), stay above the smallest normal `f64`, `2^-1022`. Below it an
/// error term can underflow and the expansion arithmetic stops being exact.
pub const MIN_MAGNITUDE: f64 = 1.0 / (1u128 << 127) as f64 / (1u64 << 15) as f64;

/// The largest magnitude a coordinate may have: `2^201`.
///
/// Why this bound: differences stay below `2^202` and the degree-4 products
/// of `incircle`, summed, stay below `2^1023`; above it they may overflow to
/// infinity (the raw `robust::incircle` then returns NaN).
pub const MAX_MAGNITUDE: f64 = (1u128 << 100) as f64 * (1u128 << 101) as f64;

/// A coordinate the predicates cannot decide exactly.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum PointError {
    /// A coordinate is NaN or infinite.
    #[error("point ({x}, {y}) has a coordinate that is NaN or infinite")]
    NotFinite {
        /// The point's x coordinate.
        x: f64,
        /// The point's y coordinate.
        y: f64,
    },
    #[error(
        "point ({x}, {y}) has a coordinate whose magnitude is outside [2^-142, 2^201] and not 0; \
         the exact predicates could underflow or overflow there"
    )]
    /// A coordinate is beyond the range in which the predicates stay exact.
    OutOfRange {
        /// The point's x coordinate.
        x: f64,
        /// The point's y coordinate.
        y: f64,
    },
}

/// A [`PointError`] together with the index of the offending point.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error("point {index}: {error}")]
pub struct IndexedPointError {
    /// The point's index in the input.
    pub index: usize,
    /// What is wrong with it.
    pub error: PointError,
}

#[inline]
fn coordinate_ok(v: f64) -> bool {
    let m = v.abs();
    m == 0.0 || (MIN_MAGNITUDE..=MAX_MAGNITUDE).contains(&m)
}

/// Accepts a point when every predicate of this crate is exact on it.
///
/// A coordinate is accepted when it is `0` (either sign) or its magnitude is
/// in `[2^-142, 2^201]`; see [`MIN_MAGNITUDE`] and [`MAX_MAGNITUDE`] for why.
///
/// ```
/// use petal_predicates::{check_point, DVec2, PointError};
/// assert!(check_point(DVec2::new(1e50, -3.5)).is_ok());
/// assert!(matches!(check_point(DVec2::new(f64::NAN, 0.0)), Err(PointError::NotFinite { .. })));
/// assert!(matches!(check_point(DVec2::new(1e-300, 0.0)), Err(PointError::OutOfRange { .. })));
/// ```
pub fn check_point(p: DVec2) -> Result<DVec2, PointError> {
    if !p.x.is_finite() || !p.y.is_finite() {
        return Err(PointError::NotFinite { x: p.x, y: p.y });
    }
    if !coordinate_ok(p.x) || !coordinate_ok(p.y) {
        return Err(PointError::OutOfRange { x: p.x, y: p.y });
    }
    Ok(p)
}

/// [`check_point`] over a slice; the error names the first bad index.
pub fn check_points(points: &[DVec2]) -> Result<(), IndexedPointError> {
    for (index, &p) in points.iter().enumerate() {
        check_point(p).map_err(|error| IndexedPointError { index, error })?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_are_the_documented_powers_of_two() {
        assert_eq!(MIN_MAGNITUDE, 2f64.powi(-142));
        assert_eq!(MAX_MAGNITUDE, 2f64.powi(201));
    }

    #[test]
    fn edges_of_the_range() {
        let ok = [0.0, -0.0, MIN_MAGNITUDE, -MIN_MAGNITUDE, MAX_MAGNITUDE, 1.0];
        for v in ok {
            assert!(check_point(DVec2::new(v, 1.0)).is_ok(), "{v}");
        }
        let too_small = MIN_MAGNITUDE * (1.0 - f64::EPSILON);
        let too_big = MAX_MAGNITUDE * (1.0 + f64::EPSILON);
        for v in [too_small, too_big, f64::MIN_POSITIVE, f64::MAX] {
            assert!(
                matches!(
                    check_point(DVec2::new(1.0, v)),
                    Err(PointError::OutOfRange { .. })
                ),
                "{v}"
            );
        }
        for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(matches!(
                check_point(DVec2::new(v, 1.0)),
                Err(PointError::NotFinite { .. })
            ));
        }
        let err = check_points(&[DVec2::ONE, DVec2::new(f64::NAN, 0.0)]).unwrap_err();
        assert_eq!(err.index, 1);
    }
}
