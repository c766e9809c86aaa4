//! Small linear algebra for task Jacobians with at most six rows, kept in a 6 × n matrix
//! whose unused rows are zero ([`crate::task::TaskKind::mask`]): the singular values of J
//! from the 6 × 6 eigenproblem of JJᵀ (stack only), damped least squares, null-space
//! projection, the cofactor null vector of an m × (m + 1) Jacobian, and the singular-value
//! gap that decides a null-space dimension.

use nalgebra::{DMatrix, DVector, Matrix6, Matrix6xX, SymmetricEigen, Vector6};

/// The damping schedule of damped least squares near kinematic singularities
/// (Maciejewski & Klein 1988; Nakamura 1991 §4): with σ_min the smallest singular value of
/// the task Jacobian, λ² = 0 when σ_min ≥ ε and λ² = (1 − (σ_min/ε)²) λ_max² below it,
/// so the damping grows smoothly from 0 at σ_min = ε to λ_max at σ_min = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampingSchedule {
    /// ε: the singular value below which damping starts (units of J: m/rad or 1).
    pub epsilon: f64,
    /// λ_max: the damping at an exact singularity (units of J).
    pub lambda_max: f64,
}

impl Default for DampingSchedule {
    fn default() -> Self {
        DampingSchedule { epsilon: 1e-2, lambda_max: 5e-2 }
    }
}

impl DampingSchedule {
    /// λ² for a Jacobian whose smallest singular value is `sigma_min`.
    pub fn lambda_squared(&self, sigma_min: f64) -> f64 {
        if sigma_min >= self.epsilon {
            0.0
        } else {
            let r = sigma_min / self.epsilon;
            (1.0 - r * r) * self.lambda_max * self.lambda_max
        }
    }
}

/// The eigen-decomposition of JJᵀ for a masked 6 × n Jacobian: squared singular values of
/// the m task rows (ascending) and the left singular vectors, in a 6 × 6 stack matrix.
#[derive(Debug, Clone, Copy)]
pub struct RowSpace {
    /// JJᵀ's eigenvectors (columns); the first `rows` belong to the task rows.
    pub u: Matrix6<f64>,
    /// σ_k² ascending for k < rows (σ_k the singular values of J); padding after.
    pub sigma2: Vector6<f64>,
    /// Task rows m.
    pub rows: usize,
}

impl RowSpace {
    /// Decomposes JJᵀ of `jac` whose rows outside `mask` are zero (m = number of ones).
    pub fn new(jac: &Matrix6xX<f64>, mask: &Vector6<f64>) -> Self {
        let mut a = Matrix6::zeros();
        for c in jac.column_iter() {
            let c: Vector6<f64> = c.into_owned();
            a.ger(1.0, &c, &c, 1.0);
        }
        Self::from_gram(a, mask)
    }

    /// Decomposes a given Gram matrix A = JJᵀ (6 × 6, rows/columns outside `mask` ignored).
    pub fn from_gram(mut a: Matrix6<f64>, mask: &Vector6<f64>) -> Self {
        let trace = a.trace();
        let pad = 2.0 * trace + 1.0;
        let mut rows = 0;
        for r in 0..6 {
            if mask[r] == 0.0 {
                a.row_mut(r).fill(0.0);
                a.column_mut(r).fill(0.0);
                a[(r, r)] = pad;
            } else {
                rows += 1;
            }
        }
        let eig = SymmetricEigen::new(a);
        let mut idx = [0usize, 1, 2, 3, 4, 5];
        idx.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
        let mut u = Matrix6::zeros();
        let mut sigma2 = Vector6::zeros();
        for (k, &i) in idx.iter().enumerate() {
            u.set_column(k, &eig.eigenvectors.column(i));
            sigma2[k] = eig.eigenvalues[i].max(0.0);
        }
        RowSpace { u, sigma2, rows }
    }

    /// The smallest singular value σ_min of the task rows of J (0 for an empty task).
    pub fn sigma_min(&self) -> f64 {
        if self.rows == 0 {
            0.0
        } else {
            self.sigma2[0].sqrt()
        }
    }

    /// The largest singular value σ_max of the task rows of J.
    pub fn sigma_max(&self) -> f64 {
        if self.rows == 0 {
            0.0
        } else {
            self.sigma2[self.rows - 1].sqrt()
        }
    }

    /// y = (JJᵀ + λ²E)⁻¹ e on the task rows, dropping directions with σ² ≤ `cutoff2`
    /// (a truncated pseudo-inverse when λ² = 0).
    pub fn solve(&self, e: &Vector6<f64>, lambda2: f64, cutoff2: f64) -> Vector6<f64> {
        let mut y = Vector6::zeros();
        for k in 0..self.rows {
            let s2 = self.sigma2[k];
            if s2 <= cutoff2 && lambda2 == 0.0 {
                continue;
            }
            let uk = self.u.column(k);
            y += uk * (uk.dot(e) / (s2 + lambda2));
        }
        y
    }
}

/// Relative cutoff on σ² below which a direction counts as lost rank in projections
/// (σ ≤ 1e-7 σ_max, i.e. σ² ≤ 1e-14 σ_max²).
pub const RANK_CUTOFF2: f64 = 1e-14;

/// out = Jᵀ y (n entries) for a 6 × n Jacobian.
pub fn jt_times(jac: &Matrix6xX<f64>, y: &Vector6<f64>, out: &mut [f64]) {
    for (o, c) in out.iter_mut().zip(jac.column_iter()) {
        *o = c.dot(y);
    }
}

/// J v (6 entries) for a 6 × n Jacobian.
pub fn j_times(jac: &Matrix6xX<f64>, v: &[f64]) -> Vector6<f64> {
    let mut r = Vector6::zeros();
    for (c, &x) in jac.column_iter().zip(v) {
        r += c * x;
    }
    r
}

/// out = (I − J⁺J) g: g projected onto the null space of J (truncated pseudo-inverse, so
/// exact even where J loses rank). Does not allocate.
pub fn project_null(jac: &Matrix6xX<f64>, rs: &RowSpace, g: &[f64], out: &mut [f64]) {
    let jg = j_times(jac, g);
    let y = rs.solve(&jg, 0.0, RANK_CUTOFF2 * rs.sigma2[rs.rows.max(1) - 1]);
    jt_times(jac, &y, out);
    for (o, &gi) in out.iter_mut().zip(g) {
        *o = gi - *o;
    }
}

/// The damped least-squares step Δq = Jᵀ(JJᵀ + λ²E)⁻¹ e, with λ² from `schedule` at J's
/// σ_min (Maciejewski & Klein). Returns λ².
pub fn damped_step(
    jac: &Matrix6xX<f64>,
    rs: &RowSpace,
    e: &Vector6<f64>,
    schedule: &DampingSchedule,
    out: &mut [f64],
) -> f64 {
    let lambda2 = schedule.lambda_squared(rs.sigma_min());
    let y = rs.solve(e, lambda2, RANK_CUTOFF2 * rs.sigma2[rs.rows.max(1) - 1]);
    jt_times(jac, &y, out);
    lambda2
}

/// The cofactor null vector of the m task rows of J when n = m + 1:
/// t_k = (−1)^k det(J with column k removed) (Cramer). It is J's null direction with an
/// orientation that varies continuously with q while J keeps full rank, and its norm is
/// the product of J's singular values.
pub fn cofactor_null_vector(jac: &Matrix6xX<f64>, mask: &Vector6<f64>, out: &mut [f64]) {
    let n = jac.ncols();
    let rows: Vec<usize> = (0..6).filter(|&r| mask[r] != 0.0).collect();
    let m = rows.len();
    debug_assert_eq!(n, m + 1);
    let mut minor = DMatrix::zeros(m, m);
    for k in 0..n {
        for (ri, &r) in rows.iter().enumerate() {
            let mut cj = 0;
            for c in 0..n {
                if c != k {
                    minor[(ri, cj)] = jac[(r, c)];
                    cj += 1;
                }
            }
        }
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        out[k] = sign * minor.clone().lu().determinant();
    }
}

/// The dimension of the numerical null space of a matrix with singular values `sigma`
/// (any order), decided by the largest gap: sort σ descending, find the k maximising
/// σ_k / σ_{k+1} (σ = 0 counts as 1e-300); the null space is the trailing n − k values
/// when that ratio is at least `min_gap` *and* σ_{k+1} ≤ √ε_mach · σ_1 (so a well-conditioned
/// matrix with a big but harmless spread has none). `min_gap` = 1e4 is this crate's default.
pub fn null_dimension_by_gap(sigma: &[f64], n: usize, min_gap: f64) -> usize {
    let mut s: Vec<f64> = sigma.to_vec();
    s.sort_by(|a, b| b.total_cmp(a));
    // Columns beyond the number of singular values are null for sure.
    let structural = n.saturating_sub(s.len());
    if s.is_empty() || s[0] == 0.0 {
        return n;
    }
    let (mut best_k, mut best_ratio) = (s.len(), 1.0);
    for k in 0..s.len() - 1 {
        let ratio = s[k] / s[k + 1].max(1e-300);
        if ratio > best_ratio {
            best_ratio = ratio;
            best_k = k + 1;
        }
    }
    let trailing_small = best_k < s.len() && s[best_k] <= f64::EPSILON.sqrt() * s[0];
    if best_ratio >= min_gap && trailing_small {
        structural + (s.len() - best_k)
    } else {
        structural
    }
}

/// From this many columns on, dense SVDs go through faer instead of nalgebra: the
/// crossover measured by `benches/gradient_projection.rs` (full SVD of [J; H], faer 1.7×
/// faster at n = 100, 2.9× at n = 400, a tie near n = 50, nalgebra 2.8× faster at n = 12).
pub const FAER_MIN_COLUMNS: usize = 64;

fn to_faer(a: &DMatrix<f64>) -> faer::Mat<f64> {
    faer::Mat::from_fn(a.nrows(), a.ncols(), |r, c| a[(r, c)])
}

/// An orthonormal basis (n × d columns) of the right null space of `a` of the given
/// dimension d: the right singular vectors of the d smallest singular values (a full SVD;
/// faer from [`FAER_MIN_COLUMNS`] columns on, nalgebra below).
pub fn null_basis(a: &DMatrix<f64>, d: usize) -> DMatrix<f64> {
    let n = a.ncols();
    // Pad to at least n rows so that the SVD returns all n right singular vectors.
    let rows = a.nrows().max(n);
    let mut sq = DMatrix::zeros(rows, n);
    sq.view_mut((0, 0), (a.nrows(), n)).copy_from(a);
    let mut basis = DMatrix::zeros(n, d);
    if n >= FAER_MIN_COLUMNS {
        if let Ok(svd) = to_faer(&sq).thin_svd() {
            // Singular values descending: the last d columns of V.
            let v = svd.V();
            for c in 0..d {
                for r in 0..n {
                    basis[(r, c)] = v[(r, n - d + c)];
                }
            }
            return basis;
        }
    }
    let svd = sq.svd(false, true);
    let vt = svd.v_t.expect("asked for V");
    let mut idx: Vec<usize> = (0..svd.singular_values.len()).collect();
    idx.sort_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]));
    for (c, &i) in idx.iter().take(d).enumerate() {
        basis.set_column(c, &vt.row(i).transpose());
    }
    basis
}

/// The singular values of a dynamic matrix (descending; faer from [`FAER_MIN_COLUMNS`] columns on).
pub fn singular_values(a: &DMatrix<f64>) -> DVector<f64> {
    if a.ncols() >= FAER_MIN_COLUMNS {
        if let Ok(s) = to_faer(a).singular_values() {
            return DVector::from_vec(s);
        }
    }
    let mut s = a.clone().singular_values();
    s.as_mut_slice().sort_by(|x, y| y.total_cmp(x));
    s
}
