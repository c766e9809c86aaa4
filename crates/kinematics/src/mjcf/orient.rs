//! `<compiler>` settings and MJCF's ways of writing a frame: `pos` plus one of `quat`
//! (w x y z), `axisangle`, `euler` (in `eulerseq`), `xyaxes`, `zaxis`; angles in the
//! compiler's unit (degrees unless `angle="radian"`). `fromto` frames of geoms follow
//! MuJoCo's `mju_quatZ2Vec` of from − to.

use nalgebra::{Isometry3, Matrix3, Quaternion, Rotation3, Translation3, Unit, UnitQuaternion, Vector3};

use super::defaults::Attrs;
use super::problem::MjcfProblem;
use super::xml::Node;

/// `<compiler>` settings faultline reads.
#[derive(Debug, Clone)]
pub(super) struct Compiler {
    /// Radians per unit of the file's angles (π/180 for degrees, the default).
    pub(super) angle: f64,
    /// Mesh folder (`meshdir`, else `assetdir`), relative to the model's folder.
    pub(super) meshdir: String,
    /// `autolimits` (default true): a range given means limited.
    pub(super) autolimits: bool,
    /// `eulerseq` (default `xyz`), three of x y z X Y Z.
    pub(super) eulerseq: [u8; 3],
    /// `inertiafromgeom`: Some(true) always, Some(false) never, None (auto) when no `<inertial>`.
    pub(super) inertiafromgeom: Option<bool>,
}

impl Compiler {
    pub(super) fn read(root: &Node) -> Result<Self, MjcfProblem> {
        let mut c = Compiler {
            angle: std::f64::consts::PI / 180.0,
            meshdir: String::new(),
            autolimits: true,
            eulerseq: *b"xyz",
            inertiafromgeom: None,
        };
        let mut assetdir = None;
        for node in root.children.iter().filter(|n| n.name == "compiler") {
            let a = Attrs::own(node);
            match a.get("angle") {
                None => {}
                Some("degree") => c.angle = std::f64::consts::PI / 180.0,
                Some("radian") => c.angle = 1.0,
                Some(v) => {
                    return Err(MjcfProblem::BadAttribute {
                        element: a.element.clone(),
                        attribute: "angle".into(),
                        value: crate::error::one_line(v),
                        expected: "degree or radian",
                    })
                }
            }
            if let Some(d) = a.get("meshdir") {
                c.meshdir = d.to_string();
            }
            if let Some(d) = a.get("assetdir") {
                assetdir = Some(d.to_string());
            }
            if let Some(v) = a.flag("autolimits", Some(true))? {
                c.autolimits = v;
            }
            if a.get("inertiafromgeom").is_some() {
                c.inertiafromgeom = a.flag("inertiafromgeom", None)?;
            }
            if let Some(s) = a.get("eulerseq") {
                let b = s.as_bytes();
                if b.len() != 3 || !b.iter().all(|c| b"xyzXYZ".contains(c)) {
                    return Err(MjcfProblem::BadAttribute {
                        element: a.element.clone(),
                        attribute: "eulerseq".into(),
                        value: crate::error::one_line(s),
                        expected: "three of x y z X Y Z",
                    });
                }
                c.eulerseq = [b[0], b[1], b[2]];
            }
        }
        if c.meshdir.is_empty() {
            if let Some(d) = assetdir {
                c.meshdir = d;
            }
        }
        Ok(c)
    }

    /// The frame `pos` + orientation of an element's attributes.
    pub(super) fn frame(&self, a: &Attrs) -> Result<Isometry3<f64>, MjcfProblem> {
        let p = a.array("pos", [0.0; 3])?;
        Ok(Isometry3::from_parts(Translation3::new(p[0], p[1], p[2]), self.orientation(a)?))
    }

    /// The orientation of an element's attributes (identity when none is given).
    pub(super) fn orientation(&self, a: &Attrs) -> Result<UnitQuaternion<f64>, MjcfProblem> {
        let bad = |key: &str, expected| MjcfProblem::BadAttribute {
            element: a.element.clone(),
            attribute: key.to_string(),
            value: crate::error::one_line(a.get(key).unwrap_or("")),
            expected,
        };
        if let Some(q) = a.numbers("quat", 4, 4)? {
            let q = Quaternion::new(q[0], q[1], q[2], q[3]);
            if q.norm() == 0.0 {
                return Err(bad("quat", "a non-zero quaternion"));
            }
            return Ok(UnitQuaternion::from_quaternion(q));
        }
        if let Some(v) = a.numbers("axisangle", 4, 4)? {
            let axis = Vector3::new(v[0], v[1], v[2]);
            let axis = Unit::try_new(axis, 0.0).ok_or_else(|| bad("axisangle", "a non-zero axis"))?;
            return Ok(UnitQuaternion::from_axis_angle(&axis, v[3] * self.angle));
        }
        if let Some(e) = a.numbers("euler", 3, 3)? {
            let mut q = UnitQuaternion::identity();
            for (k, &c) in self.eulerseq.iter().enumerate() {
                let axis = match c.to_ascii_lowercase() {
                    b'x' => Vector3::x_axis(),
                    b'y' => Vector3::y_axis(),
                    _ => Vector3::z_axis(),
                };
                let r = UnitQuaternion::from_axis_angle(&axis, e[k] * self.angle);
                // lower case: about the rotated (moving) axes; upper case: the fixed axes
                q = if c.is_ascii_lowercase() { q * r } else { r * q };
            }
            return Ok(q);
        }
        if let Some(v) = a.numbers("xyaxes", 6, 6)? {
            let x = Vector3::new(v[0], v[1], v[2]);
            let y = Vector3::new(v[3], v[4], v[5]);
            let x = x.try_normalize(0.0).ok_or_else(|| bad("xyaxes", "a non-zero x axis"))?;
            let y = (y - x * x.dot(&y))
                .try_normalize(1e-12)
                .ok_or_else(|| bad("xyaxes", "a y axis not along x"))?;
            let z = x.cross(&y);
            let r = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x, y, z]));
            return Ok(UnitQuaternion::from_rotation_matrix(&r));
        }
        if let Some(v) = a.numbers("zaxis", 3, 3)? {
            let z = Vector3::new(v[0], v[1], v[2]);
            if z.norm() == 0.0 {
                return Err(bad("zaxis", "a non-zero axis"));
            }
            return Ok(z2vec(&z));
        }
        Ok(UnitQuaternion::identity())
    }
}

/// MuJoCo's `mju_quatZ2Vec`: the smallest rotation taking z to `v` (half a turn about x
/// when `v` is −z).
pub(super) fn z2vec(v: &Vector3<f64>) -> UnitQuaternion<f64> {
    let Some(vn) = v.try_normalize(1e-15) else { return UnitQuaternion::identity() };
    let z = Vector3::z();
    let axis = z.cross(&vn);
    let s = axis.norm();
    if s < 1e-15 {
        return if vn.dot(&z) < 0.0 {
            UnitQuaternion::from_quaternion(Quaternion::new(0.0, 1.0, 0.0, 0.0))
        } else {
            UnitQuaternion::identity()
        };
    }
    let angle = s.atan2(vn.dot(&z));
    UnitQuaternion::from_axis_angle(&Unit::new_unchecked(axis / s), angle)
}
