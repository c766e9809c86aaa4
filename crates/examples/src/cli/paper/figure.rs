//! SVG figures for `faultline paper` (plotters): a small 3-D scene of shaded faces, lines and
//! labels drawn in an orthographic projection with the base-frame axes in metres, and the
//! 2-D plots (planar arm, cost curve). Faces are sorted far to near (painter's algorithm)
//! and shaded by their normal, so link solids read as solids.

use std::path::Path;

use faultline_kinematics::{Chain, Frames, Geometry};
use nalgebra::{Isometry3, Point3, Vector3};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::super::common::{CliError, CliResult};

/// Blue for "before the failure" (the configuration as commanded).
pub const BEFORE: RGBColor = RGBColor(40, 90, 170);
/// Orange-red for "after the failure".
pub const AFTER: RGBColor = RGBColor(215, 80, 30);
/// Green for the interest object (the L).
pub const OBJECT: RGBColor = RGBColor(30, 150, 70);
/// Grey for construction lines (axes of joints, the line of Sec. VII).
pub const GUIDE: RGBColor = RGBColor(110, 110, 110);

/// One drawable item of a 3-D scene, in base-frame coordinates (m).
#[derive(Debug, Clone)]
enum Item {
    /// A planar polygon, filled and optionally outlined.
    Face { points: Vec<Point3<f64>>, color: RGBColor, alpha: f64, outline: Option<RGBColor> },
    /// A straight line.
    Line { from: Point3<f64>, to: Point3<f64>, color: RGBColor, width: u32, dashed: bool },
    /// A text label.
    Label { at: Point3<f64>, text: String, color: RGBColor },
}

/// How a solid is drawn: its colour, opacity and outline.
#[derive(Debug, Clone, Copy)]
pub struct Look {
    /// Fill colour (shaded by the face normal).
    pub color: RGBColor,
    /// Opacity 0..1.
    pub alpha: f64,
    /// Edge colour, if the edges are drawn.
    pub outline: Option<RGBColor>,
}

impl Look {
    /// An opaque solid with dark edges.
    pub fn solid(color: RGBColor) -> Self {
        Look { color, alpha: 1.0, outline: Some(RGBColor(30, 30, 30)) }
    }
    /// A see-through ghost with coloured edges (the "after" configuration).
    pub fn ghost(color: RGBColor) -> Self {
        Look { color, alpha: 0.25, outline: Some(color) }
    }
}

/// A 3-D scene in the base frame (m).
#[derive(Debug, Clone, Default)]
pub struct Scene {
    items: Vec<Item>,
}

impl Scene {
    /// An empty scene.
    pub fn new() -> Self {
        Scene::default()
    }

    /// A line from `a` to `b` (base frame, m).
    pub fn line(&mut self, a: Point3<f64>, b: Point3<f64>, color: RGBColor, width: u32, dashed: bool) {
        self.items.push(Item::Line { from: a, to: b, color, width, dashed });
    }

    /// A text label at `at` (base frame, m).
    pub fn label(&mut self, at: Point3<f64>, text: impl Into<String>, color: RGBColor) {
        self.items.push(Item::Label { at, text: text.into(), color });
    }

    fn face(&mut self, points: Vec<Point3<f64>>, look: Look) {
        self.items.push(Item::Face { points, color: look.color, alpha: look.alpha, outline: look.outline });
    }

    /// A box of edge lengths `size` centred on `pose` (base frame, m).
    pub fn cuboid(&mut self, pose: &Isometry3<f64>, size: &Vector3<f64>, look: Look) {
        let h = size / 2.0;
        let corner = |sx: f64, sy: f64, sz: f64| pose * Point3::new(sx * h.x, sy * h.y, sz * h.z);
        let faces = [
            [(-1., -1., -1.), (1., -1., -1.), (1., 1., -1.), (-1., 1., -1.)],
            [(-1., -1., 1.), (1., -1., 1.), (1., 1., 1.), (-1., 1., 1.)],
            [(-1., -1., -1.), (1., -1., -1.), (1., -1., 1.), (-1., -1., 1.)],
            [(-1., 1., -1.), (1., 1., -1.), (1., 1., 1.), (-1., 1., 1.)],
            [(-1., -1., -1.), (-1., 1., -1.), (-1., 1., 1.), (-1., -1., 1.)],
            [(1., -1., -1.), (1., 1., -1.), (1., 1., 1.), (1., -1., 1.)],
        ];
        for f in faces {
            self.face(f.iter().map(|&(x, y, z)| corner(x, y, z)).collect(), look);
        }
    }

    /// A cylinder of `radius` and `length` along the z axis of `pose`, centred on it (m).
    pub fn cylinder(&mut self, pose: &Isometry3<f64>, radius: f64, length: f64, look: Look) {
        const SIDES: usize = 18;
        let ring = |z: f64| -> Vec<Point3<f64>> {
            (0..SIDES)
                .map(|k| {
                    let t = std::f64::consts::TAU * k as f64 / SIDES as f64;
                    pose * Point3::new(radius * t.cos(), radius * t.sin(), z)
                })
                .collect()
        };
        let (lo, hi) = (ring(-length / 2.0), ring(length / 2.0));
        let side = Look { outline: None, ..look };
        for k in 0..SIDES {
            let k1 = (k + 1) % SIDES;
            self.face(vec![lo[k], lo[k1], hi[k1], hi[k]], side);
        }
        self.face(lo, look);
        self.face(hi, look);
    }

    /// A shape of a link body placed at `pose` (base frame): boxes and cylinders as solids,
    /// capsules as cylinders, spheres and ellipsoids as boxes of the same widths, polylines as lines.
    pub fn geometry(&mut self, pose: &Isometry3<f64>, geometry: &Geometry, look: Look) {
        match geometry {
            Geometry::Box { size } => self.cuboid(pose, size, look),
            Geometry::Cylinder { radius, length } => self.cylinder(pose, *radius, *length, look),
            Geometry::Capsule { radius, length } => self.cylinder(pose, *radius, length + 2.0 * radius, look),
            Geometry::Sphere { radius } => self.cuboid(pose, &Vector3::repeat(2.0 * radius), look),
            Geometry::Ellipsoid { radii } => self.cuboid(pose, &(radii * 2.0), look),
            Geometry::Polyline { points } => {
                for w in points.windows(2) {
                    self.line(pose * w[0], pose * w[1], look.color, 3, look.alpha < 1.0);
                }
            }
            Geometry::Triangles { vertices, triangles } => {
                for t in triangles {
                    self.face(t.iter().map(|&i| pose * vertices[i]).collect(), look);
                }
            }
            Geometry::Mesh { .. } | Geometry::Points { .. } => {}
        }
    }

    /// Every interest object of links `links` of `chain` at `frames` (base frame).
    pub fn objects(
        &mut self,
        chain: &Chain,
        frames: &Frames,
        links: impl IntoIterator<Item = usize>,
        look: Look,
    ) {
        for k in links {
            for s in &chain.bodies[k].objects {
                self.geometry(&(frames.link_poses()[k] * s.pose), &s.geometry, look);
            }
        }
    }

    /// The kinematic skeleton: a polyline through the frame origins o_0 … o_n and the tool.
    pub fn skeleton(&mut self, frames: &Frames, color: RGBColor, width: u32, dashed: bool) {
        let mut points: Vec<Point3<f64>> =
            frames.link_poses().iter().map(|t| Point3::from(t.translation.vector)).collect();
        points.push(Point3::from(frames.tool_pose().translation.vector));
        for w in points.windows(2) {
            if (w[1] - w[0]).norm() > 1e-9 {
                self.line(w[0], w[1], color, width, dashed);
            }
        }
    }

    /// The same scene with every point mapped by `t` (e.g. from the base frame to a world
    /// frame whose z is up).
    pub fn transformed(&self, t: &Isometry3<f64>) -> Scene {
        let items = self
            .items
            .iter()
            .map(|i| match i {
                Item::Face { points, color, alpha, outline } => Item::Face {
                    points: points.iter().map(|p| t * p).collect(),
                    color: *color,
                    alpha: *alpha,
                    outline: *outline,
                },
                Item::Line { from, to, color, width, dashed } => {
                    Item::Line { from: t * from, to: t * to, color: *color, width: *width, dashed: *dashed }
                }
                Item::Label { at, text, color } => {
                    Item::Label { at: t * at, text: text.clone(), color: *color }
                }
            })
            .collect();
        Scene { items }
    }

    /// A robot pedestal: a dark cylinder of `radius` along the base z axis, under frame 0, `height` long (m).
    pub fn pedestal(&mut self, radius: f64, height: f64) {
        let pose = Isometry3::translation(0.0, 0.0, -height / 2.0);
        self.cylinder(&pose, radius, height, Look::solid(RGBColor(90, 90, 95)));
    }

    /// The smallest axis-aligned box holding every item (base frame, m).
    pub fn bounds(&self) -> Option<(Point3<f64>, Point3<f64>)> {
        let mut it = self.items.iter().flat_map(|i| match i {
            Item::Face { points, .. } => points.clone(),
            Item::Line { from, to, .. } => vec![*from, *to],
            Item::Label { at, .. } => vec![*at],
        });
        let first = it.next()?;
        Some(it.fold((first, first), |(lo, hi), p| (lo.inf(&p), hi.sup(&p))))
    }
}

/// The viewing direction of a 3-D panel.
#[derive(Debug, Clone, Copy)]
pub struct View {
    /// Rotation about the vertical (base z) axis, rad.
    pub yaw: f64,
    /// Elevation, rad.
    pub pitch: f64,
}

impl Default for View {
    fn default() -> Self {
        View { yaw: 0.6, pitch: 0.35 }
    }
}

/// A cube around `lo..hi` with a margin, so the three axes share one scale.
pub fn cube_around(lo: Point3<f64>, hi: Point3<f64>, margin: f64) -> (Point3<f64>, Point3<f64>) {
    let c = Point3::from((lo.coords + hi.coords) / 2.0);
    let half = (hi - lo).amax() / 2.0 + margin;
    (c - Vector3::repeat(half), c + Vector3::repeat(half))
}

/// One cube around every scene's bounds (with `margin`, m), so side-by-side panels share a scale.
pub fn shared_cube<'a>(
    scenes: impl IntoIterator<Item = &'a Scene>,
    margin: f64,
) -> Option<(Point3<f64>, Point3<f64>)> {
    scenes
        .into_iter()
        .filter_map(Scene::bounds)
        .reduce(|a, b| (a.0.inf(&b.0), a.1.sup(&b.1)))
        .map(|(lo, hi)| cube_around(lo, hi, margin))
}

fn shade(color: RGBColor, points: &[Point3<f64>]) -> RGBColor {
    let n = if points.len() >= 3 {
        (points[1] - points[0]).cross(&(points[2] - points[0]))
    } else {
        Vector3::z()
    };
    let light = Vector3::new(0.4, -0.5, 0.77).normalize();
    let k = if n.norm() > 1e-15 { 0.55 + 0.45 * n.normalize().dot(&light).abs() } else { 1.0 };
    let f = |c: u8| (c as f64 * k).round().clamp(0.0, 255.0) as u8;
    RGBColor(f(color.0), f(color.1), f(color.2))
}

type DrawResult<E> = Result<(), DrawingAreaErrorKind<E>>;

/// Draws `scene` in `area` with a title, the base-frame axes in metres over the cube
/// `bounds` (default: the scene's own, squared), viewed from `view`. Plotters' 3-D frame has
/// its second axis vertical; the base frame (x, y, z) maps to plotters' (y, z, x), a cyclic
/// permutation, so the picture is not mirrored and base z points up.
pub fn draw_scene<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    scene: &Scene,
    view: View,
    bounds: Option<(Point3<f64>, Point3<f64>)>,
) -> DrawResult<DB::ErrorType> {
    let Some((lo, hi)) = bounds.or_else(|| scene.bounds().map(|(l, h)| cube_around(l, h, 0.05))) else {
        return Ok(());
    };
    let map = |p: &Point3<f64>| (p.y, p.z, p.x);
    let mut chart = ChartBuilder::on(area).caption(title, ("sans-serif", 15)).margin(6).build_cartesian_3d(
        lo.y..hi.y,
        lo.z..hi.z,
        lo.x..hi.x,
    )?;
    chart.with_projection(|mut pb| {
        pb.yaw = view.yaw;
        pb.pitch = view.pitch;
        pb.scale = 0.78;
        pb.into_matrix()
    });
    chart
        .configure_axes()
        .light_grid_style(RGBColor(225, 225, 225))
        .max_light_lines(2)
        .label_style(("sans-serif", 10))
        .x_labels(4)
        .y_labels(4)
        .z_labels(4)
        .draw()?;
    // Axis names at the far end of each axis.
    let names = [
        ((lo.y, lo.z, hi.x + 0.08 * (hi.x - lo.x)), "x (m)"),
        ((hi.y + 0.08 * (hi.y - lo.y), lo.z, lo.x), "y (m)"),
        ((lo.y, hi.z + 0.04 * (hi.z - lo.z), lo.x), "z (m)"),
    ];
    chart.draw_series(names.iter().map(|&(p, t)| Text::new(t, p, ("sans-serif", 12).into_font())))?;
    // Painter's algorithm: every face and line segment sorted far to near.
    let depth = |p: &Point3<f64>| {
        let (x, y, z) = map(p);
        chart.as_coord_spec().projected_depth(&x, &y, &z)
    };
    let mut order: Vec<(i64, usize)> = scene
        .items
        .iter()
        .enumerate()
        .map(|(i, item)| {
            let d = match item {
                Item::Face { points, .. } => {
                    let c = points.iter().fold(Vector3::zeros(), |a, p| a + p.coords) / points.len() as f64;
                    depth(&Point3::from(c)) as i64
                }
                Item::Line { from, to, .. } => {
                    depth(&Point3::from((from.coords + to.coords) / 2.0)) as i64 - 1
                }
                Item::Label { .. } => i64::MIN,
            };
            (d, i)
        })
        .collect();
    order.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)));
    for (_, i) in order {
        match &scene.items[i] {
            Item::Face { points, color, alpha, outline } => {
                let pts: Vec<_> = points.iter().map(map).collect();
                chart.draw_series(std::iter::once(Polygon::new(
                    pts.clone(),
                    shade(*color, points).mix(*alpha),
                )))?;
                if let Some(o) = outline {
                    let mut closed = pts;
                    closed.push(closed[0]);
                    chart.draw_series(std::iter::once(PathElement::new(closed, o.stroke_width(1))))?;
                }
            }
            Item::Line { from, to, color, width, dashed } => {
                let style = color.stroke_width(*width);
                if *dashed {
                    chart.draw_series(DashedLineSeries::new([map(from), map(to)], 6, 4, style))?;
                } else {
                    chart.draw_series(std::iter::once(PathElement::new(vec![map(from), map(to)], style)))?;
                }
            }
            Item::Label { at, text, color } => {
                chart.draw_series(std::iter::once(Text::new(
                    text.clone(),
                    map(at),
                    ("sans-serif", 12).into_font().color(color),
                )))?;
            }
        }
    }
    Ok(())
}

/// Breaks each caption line at spaces so that none is longer than `chars` characters.
fn wrap(lines: &[String], chars: usize) -> Vec<String> {
    let mut out = Vec::new();
    for l in lines {
        let mut cur = String::new();
        for word in l.split(' ') {
            if !cur.is_empty() && cur.chars().count() + 1 + word.chars().count() > chars {
                out.push(std::mem::take(&mut cur));
            }
            if !cur.is_empty() {
                cur.push(' ');
            }
            cur.push_str(word);
        }
        out.push(cur);
    }
    out
}

/// Writes an SVG of `width` × `height` px: `draw` fills the area above the caption, and the
/// caption's lines (the figure's numbers) go below it.
pub fn write_svg(
    path: &Path,
    (width, height): (u32, u32),
    caption: &[String],
    draw: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> DrawResult<std::io::Error>,
) -> CliResult<()> {
    let fail = |e: String| CliError::Figure { path: path.display().to_string(), problem: e };
    let caption = wrap(caption, ((width as f64 - 24.0) / 6.8) as usize);
    let line = 17u32;
    let total = height + line * caption.len() as u32 + 10;
    {
        let root = SVGBackend::new(path, (width, total)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| fail(e.to_string()))?;
        let (top, bottom) = root.split_vertically(height);
        draw(&top).map_err(|e| fail(e.to_string()))?;
        for (i, text) in caption.iter().enumerate() {
            bottom
                .draw(&Text::new(
                    text.clone(),
                    (12, 4 + line as i32 * i as i32),
                    ("sans-serif", 13).into_font().color(&BLACK),
                ))
                .map_err(|e| fail(e.to_string()))?;
        }
        root.present().map_err(|e| fail(e.to_string()))?;
    }
    Ok(())
}
