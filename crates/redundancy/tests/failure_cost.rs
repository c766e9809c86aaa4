//! The failure costs as criteria: against an independent implementation of (14) (the
//! tests' own `ObjectError`), against central differences of their values with every
//! failure model (free-swinging's configuration-dependent q̃ included), and through the
//! resolvers on the paper's Sec. V arm.

mod common;

use common::{fd_gradient, q_inside, robot, ObjectError, SeededRng};
use faultline_failures::{Calibration, FailureModel, FreeSwinging, Locked};
use faultline_kinematics::{Chain, Frames};
use faultline_measures::PhiKind;
use faultline_moments::{link_moments, MeshPolicy, Moments, Weighting};
use faultline_redundancy::{CostMeasure, Criterion, FailureCost, RedundancyError};

fn geometry(chain: &Chain) -> Vec<Moments> {
    link_moments(chain, Weighting::Geometry, MeshPolicy::Hull).unwrap().0
}

/// o_i(Ω_7) of the K-1207i's L under a 0.1 rad calibration error, every joint i, equals
/// the tests' own closed-form (14) — value and analytic gradient — to 1e-10 relative.
#[test]
fn object_cost_equals_the_independent_object_error() {
    let r = robot("fixtures/robots/k1207i.toml", None);
    let chain = &r.chain;
    let q = r.configurations["home"].clone();
    let frames = Frames::at(chain, &q).unwrap();
    for i in 0..7 {
        let model = Box::new(Calibration::uniform(7, 0.1).unwrap());
        let cost = FailureCost::single(
            model,
            PhiKind::Euclidean,
            geometry(chain),
            CostMeasure::Object { link: 7 },
            i,
        )
        .unwrap();
        let oracle = ObjectError::new(chain, i + 1, 0.1);
        let (mut g, mut go) = (vec![0.0; 7], vec![0.0; 7]);
        let f = cost.gradient(&frames, &q, &mut g);
        let fo = oracle.gradient(&frames, &q, &mut go);
        assert!((f - fo).abs() <= 1e-10 * fo.abs(), "o_{}: {f} vs {fo}", i + 1);
        let scale = go.iter().fold(fo.abs(), |a, v| a.max(v.abs()));
        for j in 0..7 {
            assert!(
                (g[j] - go[j]).abs() <= 1e-10 * scale,
                "∂o_{}/∂q_{}: {} vs {}",
                i + 1,
                j + 1,
                g[j],
                go[j]
            );
        }
    }
}

/// ∇f against central differences of f, for Σ δ̂_i and for one o_i(Ω_K), under the
/// calibration, locked and free-swinging models, both φ, at random configurations of the
/// planar arm and the K-1207i. Free-swinging's q̃ has kinks where a joint's outcome
/// changes (a stop is reached, a neutral case): points whose statuses differ at q ± h are
/// skipped, and at least 60% of the points must be checked.
#[test]
fn gradients_match_central_differences() {
    let mut rng = SeededRng::splitmix(7);
    let (mut checked, mut total) = (0, 0);
    for file in ["planar3.toml", "k1207i.toml"] {
        let r = robot(&format!("fixtures/robots/{file}"), None);
        let chain = &r.chain;
        let n = chain.dof();
        let models: Vec<Box<dyn Fn() -> Box<dyn FailureModel>>> = vec![
            Box::new(move || Box::new(Calibration::uniform(n, 0.2).unwrap())),
            Box::new(move || Box::new(Locked::single(n, n / 2, 0.3).unwrap())),
            Box::new({
                let r = r.clone();
                move || Box::new(FreeSwinging::from_robot(&r).unwrap())
            }),
        ];
        for make in &models {
            for phi in [PhiKind::Euclidean, PhiKind::PathLength] {
                for measure in [CostMeasure::AllLinks, CostMeasure::Object { link: n }] {
                    let cost = FailureCost::sum(make(), phi, geometry(chain), measure).unwrap();
                    for _ in 0..6 {
                        total += 1;
                        let q = q_inside(&mut rng, chain, 0.05);
                        let h = 1e-6;
                        let statuses = |x: &[f64]| cost.measures(&Frames::at(chain, x).unwrap()).unwrap().1;
                        let s0 = statuses(&q);
                        let kink = (0..n).any(|j| {
                            let mut x = q.clone();
                            x[j] += h;
                            let sp = statuses(&x);
                            x[j] -= 2.0 * h;
                            sp != s0 || statuses(&x) != s0
                        });
                        if kink {
                            continue;
                        }
                        let mut g = vec![0.0; n];
                        let f = cost.gradient(&Frames::at(chain, &q).unwrap(), &q, &mut g);
                        let fd = fd_gradient(chain, &cost, &q, h);
                        let scale = g.iter().chain(&fd).fold(f.abs(), |a, v| a.max(v.abs())).max(1e-12);
                        for j in 0..n {
                            assert!(
                                (g[j] - fd[j]).abs() <= 1e-6 * scale,
                                "{file} {} at {q:?}: ∂f/∂q_{}: {} vs {}",
                                cost.name(),
                                j + 1,
                                g[j],
                                fd[j]
                            );
                        }
                        checked += 1;
                    }
                }
            }
        }
    }
    println!("{checked} of {total} points checked");
    assert!(checked * 10 >= total * 6, "only {checked} of {total} points checked");
}

/// Bad costs are typed errors: wrong lengths, all-zero weights, a link no joint moves, a
/// non-finite link moment; a
/// configuration the failure model refuses is NaN from the trait and a typed error from
/// `checked_value`.
#[test]
fn bad_costs_are_typed_errors() {
    let r = robot("fixtures/robots/planar3.toml", None);
    let chain = &r.chain;
    let m = || Box::new(Calibration::uniform(3, 0.1).unwrap());
    let moments = geometry(chain);
    assert!(matches!(
        FailureCost::new(m(), PhiKind::Euclidean, moments.clone(), CostMeasure::AllLinks, vec![1.0; 2]),
        Err(RedundancyError::WrongLength { .. })
    ));
    assert!(matches!(
        FailureCost::new(m(), PhiKind::Euclidean, moments[1..].to_vec(), CostMeasure::AllLinks, vec![1.0; 3]),
        Err(RedundancyError::WrongLength { .. })
    ));
    assert!(matches!(
        FailureCost::new(m(), PhiKind::Euclidean, moments.clone(), CostMeasure::AllLinks, vec![0.0; 3]),
        Err(RedundancyError::ConstantCriterion { .. })
    ));
    assert!(matches!(
        FailureCost::sum(m(), PhiKind::Euclidean, moments.clone(), CostMeasure::Object { link: 0 }),
        Err(RedundancyError::ConstantCriterion { .. })
    ));
    // A non-finite link moment is refused when the cost is made (it is not scanned again
    // on every evaluation), naming the link.
    let mut bad = moments.clone();
    bad[2].h.y = f64::NAN;
    assert!(matches!(
        FailureCost::sum(m(), PhiKind::Euclidean, bad, CostMeasure::AllLinks),
        Err(RedundancyError::Input(faultline_composite::InputError::NonFiniteMoments { link: 2 }))
    ));
    // A model for 2 joints on a 3-joint chain's frames: the failure model refuses.
    let cost = FailureCost::sum(
        Box::new(Calibration::uniform(2, 0.1).unwrap()),
        PhiKind::Euclidean,
        moments[..3].to_vec(),
        CostMeasure::AllLinks,
    )
    .unwrap();
    let q = [0.1, 0.2, 0.3];
    let frames = Frames::at(chain, &q).unwrap();
    assert!(cost.value(&frames, &q).is_nan());
    assert!(cost.last_error().is_some());
    assert!(matches!(cost.checked_value(&frames), Err(RedundancyError::Failures(_))));
}

/// Regression: a single-joint cost for a joint index past the chain was reported as a
/// `WrongLength { what: "joint index" }`; it is the input layer's index error.
#[test]
fn single_cost_with_joint_index_past_the_chain_is_an_index_error() {
    let r = robot("fixtures/robots/planar3.toml", None);
    let moments = geometry(&r.chain);
    let model = Box::new(Calibration::uniform(3, 0.1).unwrap());
    let e = FailureCost::single(model, PhiKind::Euclidean, moments, CostMeasure::AllLinks, 3).unwrap_err();
    assert!(
        matches!(
            e,
            RedundancyError::Input(faultline_composite::InputError::JointIndexOutOfRange { index: 3, n: 3 })
        ),
        "{e:?}"
    );
}
