//! `Robot.view(...)`: the page of `faultline view` as a `View` — shown inline in Jupyter
//! (`_repr_html_`: an `<iframe srcdoc>`, so the page's scripts run), written by `.save`.

use std::path::PathBuf;

use faultline::view::{self, ViewSpec};
use faultline::{CostSpec, MeasureSpec, Model, TaskSpec};
use pyo3::prelude::*;

/// A self-contained 3-D page of a robot's failures (three.js embedded, no network): the
/// arm, each joint's failure motion, the links' shares of its measure and, when asked for,
/// the self-motion loops with the cost along them. The same page as `faultline view`.
#[pyclass(module = "faultline", frozen)]
pub struct View {
    /// The page's HTML.
    html: String,
}

/// How `Robot.view` was asked: the measure and, optionally, the self-motion.
pub struct ViewRequest {
    /// The measure (failure, φ, weighting, mesh policy, link).
    pub measure: MeasureSpec,
    /// The task and the cost's joint, with `all_loops`, when the self-motion is drawn.
    pub self_motion: Option<(TaskSpec, Option<usize>, bool)>,
    /// The scene file of the obstacles and whether meshes are convex hulls, when drawn.
    pub scene: Option<(PathBuf, bool)>,
}

/// The view of `model` at `q` (the work of `Robot.view`, outside the GIL).
pub fn build(model: &Model, q: &[f64], request: ViewRequest) -> faultline::Result<View> {
    let self_motion = match request.self_motion {
        Some((task, joint, all_loops)) => Some((
            task.task(model.chain(), q)?,
            CostSpec { measure: request.measure.clone(), joint },
            all_loops,
        )),
        None => None,
    };
    let mut scene = view::scene(model, q, &ViewSpec { measure: request.measure, self_motion })?;
    if let Some((path, hull)) = &request.scene {
        let obstacles = faultline::clearances::load_scene(path)?;
        view::add_obstacles(&mut scene, model, q, &obstacles, *hull)?;
    }
    Ok(View { html: view::page(&scene)? })
}

/// `text` with the five characters HTML gives meaning to escaped (for an attribute value).
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + text.len() / 8);
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

#[pymethods]
impl View {
    /// The page's HTML (one self-contained file).
    #[getter]
    fn html(&self) -> &str {
        &self.html
    }

    /// The scene embedded in the page, as JSON text (`{"robot", "q", "joints": [...], ...}`,
    /// the numbers of `faultline frames --json` and `measure --json`).
    #[getter]
    fn scene_json(&self) -> &str {
        view::embedded_scene(&self.html).unwrap_or("null")
    }

    /// Writes the page to `path` (HTML; opens from disk in a browser, no network needed).
    fn save(&self, path: PathBuf) -> PyResult<()> {
        std::fs::write(&path, &self.html).map_err(|e| {
            pyo3::exceptions::PyOSError::new_err(format!("{}: cannot write the view: {e}", path.display()))
        })
    }

    /// The page inline in Jupyter: an iframe whose `srcdoc` is the page, so its scripts run.
    fn _repr_html_(&self) -> String {
        format!(
            "<iframe srcdoc=\"{}\" style=\"width: 100%; height: 640px; border: 1px solid #d8dbe0;\" \
             sandbox=\"allow-scripts\"></iframe>",
            escape(&self.html)
        )
    }

    fn __repr__(&self) -> String {
        format!("View({:.1} MB of HTML)", self.html.len() as f64 / 1e6)
    }
}
