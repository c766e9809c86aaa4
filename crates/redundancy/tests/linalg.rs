//! Linear algebra against nalgebra's SVD: the 6 × 6 row-space eigenproblem, the cofactor
//! null vector, the damping schedule's closed form, the singular-value gap, and the faer
//! path (n ≥ FAER_MIN_COLUMNS) against nalgebra on a matrix of known rank.

mod common;

use common::SeededRng;
use faultline_redundancy::linalg::{
    cofactor_null_vector, null_basis, null_dimension_by_gap, project_null, singular_values, DampingSchedule,
    RowSpace, FAER_MIN_COLUMNS,
};
use faultline_redundancy::TaskKind;
use nalgebra::{DMatrix, Matrix6xX};

fn random_jacobian(rng: &mut SeededRng, n: usize, kind: TaskKind) -> Matrix6xX<f64> {
    let mask = kind.mask();
    Matrix6xX::from_fn(n, |r, _| if mask[r] != 0.0 { 2.0 * rng.uniform() - 1.0 } else { 0.0 })
}

fn task_block(j: &Matrix6xX<f64>, kind: TaskKind) -> DMatrix<f64> {
    let mask = kind.mask();
    let rows: Vec<usize> = (0..6).filter(|&r| mask[r] != 0.0).collect();
    DMatrix::from_fn(rows.len(), j.ncols(), |r, c| j[(rows[r], c)])
}

#[test]
fn row_space_singular_values_and_projection_match_nalgebra_svd() {
    let mut rng = SeededRng::splitmix(3);
    let mut checked = 0;
    for kind in [TaskKind::Plane, TaskKind::Position, TaskKind::Pose] {
        for n in [kind.rows() + 1, 9, 40] {
            let j = random_jacobian(&mut rng, n, kind);
            let rs = RowSpace::new(&j, &kind.mask());
            let s = singular_values(&task_block(&j, kind));
            assert!((rs.sigma_min() - s[s.len() - 1]).abs() < 1e-12 * s[0]);
            assert!((rs.sigma_max() - s[0]).abs() < 1e-12 * s[0]);
            let g: Vec<f64> = (0..n).map(|_| rng.uniform() - 0.5).collect();
            let mut pg = vec![0.0; n];
            project_null(&j, &rs, &g, &mut pg);
            let jb = task_block(&j, kind);
            let pinv = jb.clone().svd(true, true).pseudo_inverse(1e-12).unwrap();
            let gv = nalgebra::DVector::from_vec(g);
            let expect = &gv - &pinv * (&jb * &gv);
            for i in 0..n {
                assert!((pg[i] - expect[i]).abs() < 1e-10, "{} vs {}", pg[i], expect[i]);
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 9);
}

#[test]
fn cofactor_vector_is_the_null_direction_with_norm_the_product_of_singular_values() {
    let mut rng = SeededRng::splitmix(11);
    for kind in [TaskKind::Plane, TaskKind::Position, TaskKind::Pose] {
        let n = kind.rows() + 1;
        let j = random_jacobian(&mut rng, n, kind);
        let mut t = vec![0.0; n];
        cofactor_null_vector(&j, &kind.mask(), &mut t);
        let jb = task_block(&j, kind);
        let jt = &jb * nalgebra::DVector::from_vec(t.clone());
        let norm = t.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!(jt.norm() < 1e-12 * norm.max(1.0));
        let prod: f64 = singular_values(&jb).iter().product();
        assert!((norm - prod).abs() < 1e-10 * prod, "{norm} vs {prod}");
    }
}

#[test]
fn damping_schedule_closed_form() {
    let d = DampingSchedule { epsilon: 0.1, lambda_max: 0.5 };
    assert_eq!(d.lambda_squared(0.2), 0.0);
    assert_eq!(d.lambda_squared(0.1), 0.0);
    assert!((d.lambda_squared(0.0) - 0.25).abs() < 1e-15);
    assert!((d.lambda_squared(0.05) - 0.75 * 0.25).abs() < 1e-15);
}

#[test]
fn null_dimension_from_the_largest_gap() {
    assert_eq!(null_dimension_by_gap(&[3.0, 2.0, 1.0, 1e-9, 2e-10], 5, 1e4), 2);
    assert_eq!(null_dimension_by_gap(&[3.0, 2.0, 1.0], 3, 1e4), 0);
    // A big spread without a small trailing value is no null space.
    assert_eq!(null_dimension_by_gap(&[1.0, 1e-5], 2, 1e4), 0);
    // Fewer singular values than columns: the missing ones are null.
    assert_eq!(null_dimension_by_gap(&[2.0, 1.0], 4, 1e4), 2);
    assert_eq!(null_dimension_by_gap(&[2.0, 1.0, 0.0], 3, 1e4), 1);
}

#[test]
fn faer_and_nalgebra_agree_on_a_matrix_of_known_rank() {
    let mut rng = SeededRng::splitmix(5);
    let n = FAER_MIN_COLUMNS + 6;
    let rank = n - 10;
    let b = DMatrix::from_fn(n + 6, rank, |_, _| rng.uniform() - 0.5);
    let c = DMatrix::from_fn(rank, n, |_, _| rng.uniform() - 0.5);
    let a = &b * &c;
    let s_faer = singular_values(&a);
    let s_nalg = {
        let mut s = a.clone().singular_values();
        s.as_mut_slice().sort_by(|x, y| y.total_cmp(x));
        s
    };
    for i in 0..n {
        assert!((s_faer[i] - s_nalg[i]).abs() < 1e-10 * s_nalg[0], "{i}: {} vs {}", s_faer[i], s_nalg[i]);
    }
    let d = null_dimension_by_gap(s_faer.as_slice(), n, 1e4);
    assert_eq!(d, 10);
    let nb = null_basis(&a, d);
    assert!((&a * &nb).norm() < 1e-10 * s_nalg[0]);
    assert!((nb.transpose() * &nb - DMatrix::identity(d, d)).norm() < 1e-10);
}
