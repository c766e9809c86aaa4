//! The values of the multi-object measure δ̂_i = Σ_{k≥i} o_i(Ω_k) (22) for every joint in
//! O(n) (26), (31): with the frames given, or straight from q.

use faultline_composite::check::first_non_finite;
use faultline_composite::{
    outboard_axial_moments, outboard_axial_moments_from_q, AxialMoments, JointErrors, Links, LocalChain,
};
use faultline_kinematics::{Frames, JointKind};

use crate::error::{MeasuresError, Result};
use crate::phi::Phi;
use crate::scratch::{MeasureScratch, Measures};

/// δ̂_i for every joint i in O(n): φ(q̃_i)·ẑ_i·I*_i ẑ_i for revolute i (26), q̃_i²·U_i for
/// prismatic i (31), into `out.value[i-1]` (ρ-units × m²; `out.gradient` is not touched).
/// `objects` are what moves: every link's moments (n + 1 entries, link k's at `[k]` in link
/// frame k — a slice, checked on every call, or a [`LinkMoments`](crate::LinkMoments),
/// checked once when made and rotated in its split form), or one
/// [`Object`](crate::Object) Ω_K on link K, for which δ̂_i is the single-object measure
/// o_i(Ω_K) (7), (14), (15). φ is the point-error shape ((2) path length, (3) distance) and
/// `errors` each joint's q̃_i (from any failure model; only the values are read).
///
/// ```
/// use faultline_measures::{multi_object_measures, Frames, JointErrors, Measures, Moments, Object, PathLength, MeasureScratch};
/// use faultline_kinematics::{dh_chain, DhLink};
/// use nalgebra::{Matrix3, Vector3};
/// let chain = dh_chain("one", &[DhLink::revolute(1.0, 0.0, 0.0)]).unwrap();
/// let frames = Frames::at(&chain, &[0.0]).unwrap();
/// let bob = Moments::from_inertial(2.0, Vector3::zeros(), Matrix3::zeros()); // 1 m from the axis
/// let errors = JointErrors::new(vec![0.5], vec![0.0]).unwrap();
/// let (mut ws, mut out) = (MeasureScratch::new(1), Measures::new(1));
/// multi_object_measures(&frames, &Object { link: 1, moments: &bob }, &PathLength, &errors, &mut ws, &mut out).unwrap();
/// assert!((out.value[0] - 2.0 * 0.25).abs() < 1e-15); // m · q̃² · r²
/// ```
pub fn multi_object_measures<L: Links + ?Sized>(
    frames: &Frames,
    objects: &L,
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut MeasureScratch,
    out: &mut Measures,
) -> Result<()> {
    let n = frames.dof();
    ws.check_call(n, errors, out)?;
    outboard_axial_moments(frames, objects, &mut ws.axial)?;
    values_after_pass(frames.kinds(), phi, errors, ws, out);
    non_finite_result(first_non_finite(&out.value), errors, n)
}

/// [`multi_object_measures`] at configuration `q` (rad or m per joint) straight from the
/// chain's constant joint placements, with no [`Frames`]: the same values at
/// `Frames::at(chain, q)` to rounding, from one backward pass in the joints' own frames
/// ([`outboard_axial_moments_from_q`]) — the forward kinematics fused away. Fills
/// `out.value`; `out.gradient` is not touched.
///
/// ```
/// use faultline_measures::{multi_object_measures_from_q, JointErrors, LocalChain, Measures, Moments, PathLength, MeasureScratch};
/// use faultline_kinematics::{dh_chain, DhLink};
/// use nalgebra::{Matrix3, Vector3};
/// let chain = LocalChain::new(&dh_chain("two", &[DhLink::revolute(1.0, 0.0, 0.0); 2]).unwrap());
/// let bob = Moments::from_inertial(1.0, Vector3::zeros(), Matrix3::zeros());
/// let errors = JointErrors::new(vec![0.5, 0.5], vec![0.0; 4]).unwrap();
/// let (mut ws, mut out) = (MeasureScratch::new(2), Measures::new(2));
/// multi_object_measures_from_q(&chain, &[0.0, 0.0], &[Moments::default(), bob, bob], &PathLength, &errors, &mut ws, &mut out).unwrap();
/// assert!((out.value[0] - 0.25 * 5.0).abs() < 1e-12); // q̃² (1² + 2²)
/// ```
pub fn multi_object_measures_from_q<L: Links + ?Sized>(
    chain: &LocalChain,
    q: &[f64],
    objects: &L,
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut MeasureScratch,
    out: &mut Measures,
) -> Result<()> {
    let n = chain.dof();
    ws.check_call(n, errors, out)?;
    outboard_axial_moments_from_q(chain, q, objects, &mut ws.axial)?;
    values_after_pass(chain.kinds(), phi, errors, ws, out);
    match first_non_finite(&out.value) {
        None => Ok(()),
        Some(i) => Err(MeasuresError::NonFiniteResult { joint: i + 1 }),
    }
}

/// φ at every joint's error, then the values (26), (31) from the axial moments the pass
/// left in `ws`, into `out.value`: the part both value routes share after their pass.
fn values_after_pass(
    kinds: &[JointKind],
    phi: &dyn Phi,
    errors: &JointErrors,
    ws: &mut MeasureScratch,
    out: &mut Measures,
) {
    ws.phi.evaluate(phi, kinds, &errors.value, false);
    values_from_axial(kinds, &ws.phi.value, errors, &ws.axial, &mut out.value);
}

/// The error for a non-finite result at joint `bad` (0-based), if any: the precise input
/// error if there is one (a non-finite ∇q̃ entry), else the result's own.
pub(crate) fn non_finite_result(bad: Option<usize>, errors: &JointErrors, n: usize) -> Result<()> {
    match bad {
        None => Ok(()),
        Some(i) => {
            errors.check(n)?;
            Err(MeasuresError::NonFiniteResult { joint: i + 1 })
        }
    }
}

/// Values from each joint's U_i and ẑ_i·I*_i ẑ_i: (26) and (31).
fn values_from_axial(
    kinds: &[JointKind],
    phi: &[f64],
    errors: &JointErrors,
    axial: &[AxialMoments],
    value: &mut [f64],
) {
    let joints = axial.iter().zip(kinds).zip(errors.value.iter().zip(phi));
    for (v, ((a, kind), (e, phi_e))) in value.iter_mut().zip(joints) {
        *v = joint_value(*kind, *phi_e, *e, a.about_axis, a.mass);
    }
}

/// One joint's δ̂ from its error `e`, φ(e) and links i..n's moment about its axis
/// (revolute, (26): φ(q̃)·ẑ·I*ẑ) or their mass (prismatic, (31): q̃²·U).
#[inline(always)]
pub(crate) fn joint_value(kind: JointKind, phi_e: f64, e: f64, about_axis: f64, mass: f64) -> f64 {
    match kind {
        JointKind::Revolute => phi_e * about_axis,
        JointKind::Prismatic => e * e * mass,
    }
}
