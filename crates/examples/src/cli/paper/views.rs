//! One 3-D view (`faultline view`'s page) per example of `faultline paper`, so the paper's
//! arms can be turned around: each at its global worst configuration (the K-1207i
//! calibration example at its start, and the 12-link arm at its first minimising
//! configuration), with the example's failure, φ and object, and — for the three examples
//! whose self-motion is a curve — the self-motion loop through it with the example's cost.

use std::path::{Path, PathBuf};

use faultline::view::{self, ViewSpec};
use faultline::{CostSpec, MeasureSpec, Model};
use faultline_measures::PhiKind;
use faultline_redundancy::{Task, TaskKind};

use super::shared::fixture;
use super::PaperOut;
use crate::cli::common::{flagged, CliResult};

/// What one example's view shows.
struct Example<'a> {
    /// The page's file name in the output directory.
    file: &'static str,
    /// The fixture.
    robot: &'static str,
    /// The configuration shown (rad).
    q: &'a [f64],
    /// The failure spec, φ and link K of the example's measure.
    measure: MeasureSpec,
    /// The self-motion's task kind and the cost's joint, if traced.
    self_motion: Option<(TaskKind, Option<usize>)>,
}

fn spec(failure: &str, phi: PhiKind, link: Option<usize>) -> MeasureSpec {
    MeasureSpec { phi, link, ..MeasureSpec::new(failure) }
}

/// Writes the views of the examples in `out` into `dir` and returns their paths.
pub fn write(dir: &Path, out: &PaperOut) -> CliResult<Vec<PathBuf>> {
    let mut examples = Vec::new();
    if let Some(p) = &out.planar {
        examples.push(Example {
            file: "view-planar.html",
            robot: "planar3",
            q: &p.worst.q,
            measure: spec("free-swinging", PhiKind::Euclidean, None),
            self_motion: Some((TaskKind::Plane, None)),
        });
    }
    if let Some(c) = &out.k1207i_calibration {
        examples.push(Example {
            file: "view-k1207i-calibration.html",
            robot: "k1207i",
            q: &c.start_q,
            measure: spec("calibration:0.1", PhiKind::Euclidean, Some(7)),
            self_motion: Some((TaskKind::Pose, None)),
        });
    }
    if let Some(f) = &out.k1207i_free_swinging {
        examples.push(Example {
            file: "view-k1207i-free-swinging.html",
            robot: "k1207i-solids",
            q: &f.worst.q,
            measure: spec("free-swinging:1", PhiKind::PathLength, None),
            self_motion: Some((TaskKind::Pose, Some(1))),
        });
    }
    if let Some(l) = &out.link12 {
        if let Some(q) = l.configurations.first() {
            examples.push(Example {
                file: "view-link12.html",
                robot: "link12",
                q,
                measure: spec("calibration:0.1", PhiKind::Euclidean, Some(12)),
                self_motion: None,
            });
        }
    }
    let mut written = Vec::new();
    for e in examples {
        let model = Model::new(fixture(e.robot)?);
        let self_motion = match e.self_motion {
            Some((kind, joint)) => Some((
                Task::at(kind, model.chain(), e.q)?,
                CostSpec { measure: e.measure.clone(), joint },
                false,
            )),
            None => None,
        };
        let scene =
            view::scene(&model, e.q, &ViewSpec { measure: e.measure, self_motion }).map_err(flagged)?;
        let path = dir.join(e.file);
        std::fs::write(&path, view::page(&scene)?)
            .map_err(|source| crate::cli::view::WriteError { path: path.display().to_string(), source })?;
        written.push(path);
    }
    Ok(written)
}
