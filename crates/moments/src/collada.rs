//! The COLLADA scene graph: which geometries a DAE file's visual scene instantiates, and
//! where. Crate-internal, except its error type [`ColladaProblem`].
//!
//! mesh-loader 0.1 reads COLLADA geometry well but places it wrongly: it composes nested
//! node transforms child-first (`child · parent`), applies `<unit meter>` to the vertices
//! before the node transforms (so node translations stay in file units), drops every
//! node transform within 0.01 of the identity (a 3 mm offset disappears), keeps one
//! placement per geometry however often it is instantiated, and ignores `<instance_node>`.
//! So this module reads `<asset><unit>`, `<library_visual_scenes>`, `<library_nodes>` and
//! `<scene>` itself, and gives mesh-loader the text without the visual scenes, from which
//! it returns every geometry's raw vertices named by the geometry's id.
//!
//! `<up_axis>` is ignored, as RViz and MoveIt do: ROS reads mesh coordinates as they are.

use std::collections::HashMap;

use nalgebra::{Matrix4, Rotation3, Unit, Vector3};
use roxmltree::{Document, Node, ParsingOptions};

/// Deepest node nesting (through `<node>` and `<instance_node>`) accepted.
const MAX_DEPTH: usize = 64;

/// The deepest XML element nesting accepted in a COLLADA file.
const MAX_XML_DEPTH: usize = 512;
/// Most geometry instances accepted (instance_node graphs can multiply them).
const MAX_INSTANCES: usize = 100_000;

/// What the file's scene places: each geometry id with its placement in the file frame
/// (metres: `<unit meter>` applied last, outermost).
#[derive(Debug)]
pub(crate) struct Scene {
    /// (geometry id, placement), in document order; empty when the file has no visual
    /// scene or its scene instantiates nothing (then every geometry is used once, placed
    /// by `unit` only).
    pub instances: Vec<(String, Matrix4<f64>)>,
    /// `<asset><unit meter>` (metres per file unit), 1 when absent.
    pub unit: f64,
    /// The text without `<library_visual_scenes>`, `<library_nodes>` and `<scene>`.
    pub stripped: String,
}

/// What is wrong with a COLLADA file's XML or scene graph.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ColladaProblem {
    /// The text is not well-formed XML.
    #[error("{0}")]
    Xml(#[from] roxmltree::Error),
    /// The XML nests deeper than accepted.
    #[error("XML nested deeper than {max} elements (at byte {byte})")]
    TooDeep {
        /// The deepest nesting accepted.
        max: usize,
        /// Byte offset of the first element too deep.
        byte: usize,
    },
    /// The root element is not `<COLLADA>`.
    #[error("root element is <{root}>, not <COLLADA>")]
    NotCollada {
        /// The root element's local name.
        root: String,
    },
    /// `<unit meter>` is not a finite positive number.
    #[error("<unit meter=\"{value}\"> must be a finite, positive number")]
    BadUnit {
        /// The attribute as written.
        value: String,
    },
    /// Nodes nest too deep, or an `<instance_node>` is cyclic.
    #[error("nodes nested deeper than {max} (or a cyclic <instance_node>)")]
    NodesTooDeep {
        /// The deepest nesting accepted.
        max: usize,
    },
    /// A `url` is not a local `#id` reference.
    #[error("<{element} url=\"{url}\">: only local references (#id) are supported")]
    NonLocalReference {
        /// The referring element (`instance_geometry`, `instance_node`, ...).
        element: &'static str,
        /// The url as written.
        url: String,
    },
    /// A `url` names an id no element has.
    #[error("<{element} url=\"{url}\">: no element has id '{id}'")]
    MissingId {
        /// The referring element.
        element: &'static str,
        /// The url as written.
        url: String,
        /// The id looked for.
        id: String,
    },
    /// A mesh's `<input source="#…">` names an id no element has.
    #[error("geometry '{geometry}': <input source=\"{reference}\"> names no element")]
    MissingSource {
        /// The geometry's id.
        geometry: String,
        /// The `source` attribute as written.
        reference: String,
    },
    /// A `<p>` index points past the entries of the source its input reads.
    #[error("geometry '{geometry}': <{primitive}> index {index} of its {semantic} input is past that source's {count} entries")]
    IndexOutOfRange {
        /// The geometry's id.
        geometry: String,
        /// The primitive element (`triangles`, `polylist`, …).
        primitive: String,
        /// The input's semantic (`VERTEX`, `NORMAL`, …).
        semantic: String,
        /// The index found.
        index: u64,
        /// The source's entry count (its accessor's `count`).
        count: u64,
    },
    /// The scene instantiates too many geometries.
    #[error("more than {max} geometry instances")]
    TooManyInstances {
        /// The most accepted.
        max: usize,
    },
    /// A geometry's composed placement is not finite.
    #[error("the placement of geometry '{geometry}' is not finite")]
    PlacementNotFinite {
        /// The geometry id.
        geometry: String,
    },
    /// A `<rotate>` axis is zero.
    #[error("<rotate> axis {axis:?} is zero")]
    ZeroRotateAxis {
        /// The axis as written.
        axis: [f64; 3],
    },
    /// A `<lookat>` is degenerate (eye at target, or up along the view).
    #[error("<lookat> is degenerate")]
    DegenerateLookat,
    /// `<skew>` is not supported.
    #[error("<skew> node transforms are not supported")]
    SkewUnsupported,
    /// A transform element holds text that is not finite numbers.
    #[error("<{element}> holds something other than finite numbers")]
    NotNumbers {
        /// The element's local name.
        element: String,
    },
    /// A transform element holds the wrong count of numbers.
    #[error("<{element}> holds {got} numbers, not {expected}")]
    WrongCount {
        /// The element's local name.
        element: String,
        /// Numbers found.
        got: usize,
        /// Numbers needed.
        expected: usize,
    },
}

/// Reads the scene of COLLADA text.
pub(crate) fn read(text: &str) -> Result<Scene, ColladaProblem> {
    // Some exporters write a DOCTYPE; roxmltree refuses DTDs unless asked.
    let options = ParsingOptions { allow_dtd: true, ..ParsingOptions::default() };
    let doc = Document::parse_with_options(text, options)?;
    // mesh-loader re-parses the text recursively: refuse markup deep enough to overflow
    // its stack (an abort no error handling can catch). Real COLLADA nests a few dozen deep.
    if let Some(deep) = doc.descendants().find(|n| n.ancestors().nth(MAX_XML_DEPTH).is_some()) {
        return Err(ColladaProblem::TooDeep { max: MAX_XML_DEPTH, byte: deep.range().start });
    }
    let root = doc.root_element();
    if name(root) != "COLLADA" {
        return Err(ColladaProblem::NotCollada { root: name(root).to_string() });
    }
    let unit = match child(root, "asset").and_then(|a| child(a, "unit")) {
        Some(u) => match attr(u, "meter") {
            Some(v) => {
                let bad = || ColladaProblem::BadUnit { value: v.to_string() };
                let m: f64 = v.trim().parse().map_err(|_| bad())?;
                if !(m.is_finite() && m > 0.0) {
                    return Err(bad());
                }
                m
            }
            None => 1.0,
        },
        None => 1.0,
    };
    let mut ids: HashMap<&str, Node<'_, '_>> = HashMap::new();
    for e in doc.descendants().filter(Node::is_element) {
        if let Some(id) = attr(e, "id") {
            ids.entry(id).or_insert(e);
        }
    }
    check_geometries(root, &ids)?;
    let visual_scene = match child(root, "scene").and_then(|s| child(s, "instance_visual_scene")) {
        Some(ivs) => Some(lookup(&ids, attr(ivs, "url").unwrap_or(""), "instance_visual_scene")?),
        // No <scene>: the first visual scene, if any.
        None => elements(root)
            .filter(|&c| name(c) == "library_visual_scenes")
            .flat_map(elements)
            .find(|&c| name(c) == "visual_scene"),
    };
    let mut instances = Vec::new();
    if let Some(vs) = visual_scene {
        let m = Matrix4::new_nonuniform_scaling(&Vector3::repeat(unit));
        let mut stack: Vec<(Node<'_, '_>, Matrix4<f64>, usize)> =
            elements(vs).filter(|&c| name(c) == "node").map(|c| (c, m, 1)).collect();
        stack.reverse();
        while let Some((node, parent, depth)) = stack.pop() {
            if depth > MAX_DEPTH {
                return Err(ColladaProblem::NodesTooDeep { max: MAX_DEPTH });
            }
            let mut placement = parent;
            for c in elements(node) {
                if let Some(t) = transform(c)? {
                    placement *= t;
                }
            }
            let mut below = Vec::new();
            for c in elements(node) {
                match name(c) {
                    "node" => below.push(c),
                    "instance_node" => {
                        below.push(lookup(&ids, attr(c, "url").unwrap_or(""), "instance_node")?)
                    }
                    "instance_geometry" => {
                        let url = attr(c, "url").unwrap_or("");
                        let Some(id) = url.strip_prefix('#') else {
                            return Err(ColladaProblem::NonLocalReference {
                                element: "instance_geometry",
                                url: url.to_string(),
                            });
                        };
                        if instances.len() >= MAX_INSTANCES {
                            return Err(ColladaProblem::TooManyInstances { max: MAX_INSTANCES });
                        }
                        if !placement.iter().all(|v| v.is_finite()) {
                            return Err(ColladaProblem::PlacementNotFinite { geometry: id.to_string() });
                        }
                        instances.push((id.to_string(), placement));
                    }
                    _ => {}
                }
            }
            stack.extend(below.into_iter().rev().map(|c| (c, placement, depth + 1)));
        }
    }
    let mut stripped = String::with_capacity(text.len());
    let mut at = 0;
    for c in elements(root) {
        if matches!(name(c), "library_visual_scenes" | "library_nodes" | "scene") {
            let span = c.range();
            stripped.push_str(&text[at..span.start]);
            at = span.end;
        }
    }
    stripped.push_str(&text[at..]);
    Ok(Scene { instances, unit, stripped })
}

/// Checks what mesh-loader would otherwise panic on: every mesh `<input source>` names an
/// element, and every `<p>` index is below the entry count of the source its input reads
/// (a `<vertices>` input reads its POSITION source).
fn check_geometries(root: Node<'_, '_>, ids: &HashMap<&str, Node<'_, '_>>) -> Result<(), ColladaProblem> {
    let geometries = elements(root)
        .filter(|&c| name(c) == "library_geometries")
        .flat_map(elements)
        .filter(|&g| name(g) == "geometry");
    for geometry in geometries {
        let gid = attr(geometry, "id").unwrap_or("").to_string();
        let Some(mesh) = child(geometry, "mesh") else { continue };
        let target = |input: Node<'_, '_>| -> Result<Option<Node<'_, '_>>, ColladaProblem> {
            let Some(source) = attr(input, "source") else { return Ok(None) };
            let missing =
                || ColladaProblem::MissingSource { geometry: gid.clone(), reference: source.to_string() };
            let id = source.strip_prefix('#').ok_or_else(missing)?;
            ids.get(id).copied().map(Some).ok_or_else(missing)
        };
        // every input of the mesh, at any depth (vertices, primitives)
        for input in mesh.descendants().filter(|&e| e.is_element() && name(e) == "input") {
            target(input)?;
        }
        for primitive in elements(mesh).filter(|&e| child(e, "p").is_some()) {
            let inputs: Vec<Node<'_, '_>> = elements(primitive).filter(|&e| name(e) == "input").collect();
            let offset = |i: &Node<'_, '_>| {
                attr(*i, "offset").and_then(|o| o.trim().parse::<usize>().ok()).unwrap_or(0)
            };
            let stride = inputs.iter().map(|i| offset(i) + 1).max().unwrap_or(1);
            // (offset, semantic, entry count) of every input whose count is known
            let mut counted = Vec::new();
            for input in &inputs {
                let Some(mut node) = target(*input)? else { continue };
                if name(node) == "vertices" {
                    let position = elements(node)
                        .find(|&e| name(e) == "input" && attr(e, "semantic") == Some("POSITION"));
                    match position.map(target).transpose()?.flatten() {
                        Some(n) => node = n,
                        None => continue,
                    }
                }
                let count = child(node, "technique_common")
                    .and_then(|t| child(t, "accessor"))
                    .and_then(|a| attr(a, "count"))
                    .and_then(|c| c.trim().parse::<u64>().ok());
                if let Some(count) = count {
                    counted.push((offset(input), attr(*input, "semantic").unwrap_or("?"), count));
                }
            }
            if counted.is_empty() {
                continue;
            }
            for p in elements(primitive).filter(|&e| name(e) == "p") {
                for (k, word) in p.text().unwrap_or("").split_ascii_whitespace().enumerate() {
                    let Ok(index) = word.parse::<u64>() else {
                        return Err(ColladaProblem::NotNumbers { element: "p".into() });
                    };
                    for &(o, semantic, count) in &counted {
                        if k % stride == o && index >= count {
                            return Err(ColladaProblem::IndexOutOfRange {
                                geometry: gid.clone(),
                                primitive: name(primitive).to_string(),
                                semantic: semantic.to_string(),
                                index,
                                count,
                            });
                        }
                    }
                }
            }
        }
    }
    Ok(())
}

/// The element children of `e`.
fn elements<'a, 'input>(e: Node<'a, 'input>) -> impl Iterator<Item = Node<'a, 'input>> {
    e.children().filter(Node::is_element)
}

/// The first element child of `e` with local name `local`.
fn child<'a, 'input>(e: Node<'a, 'input>, local: &str) -> Option<Node<'a, 'input>> {
    elements(e).find(|&c| name(c) == local)
}

/// The local name of an element (any namespace ignored).
fn name<'input>(e: Node<'_, 'input>) -> &'input str {
    e.tag_name().name()
}

/// The value of the first attribute of `e` with local name `key` (any namespace).
fn attr<'a>(e: Node<'a, '_>, key: &str) -> Option<&'a str> {
    e.attributes().find(|a| a.name() == key).map(|a| a.value())
}

fn lookup<'a, 'input>(
    ids: &HashMap<&str, Node<'a, 'input>>,
    url: &str,
    element: &'static str,
) -> Result<Node<'a, 'input>, ColladaProblem> {
    let id = url
        .strip_prefix('#')
        .ok_or_else(|| ColladaProblem::NonLocalReference { element, url: url.to_string() })?;
    ids.get(id).copied().ok_or_else(|| ColladaProblem::MissingId {
        element,
        url: url.to_string(),
        id: id.to_string(),
    })
}

/// The matrix of a node's transform element (`None` for other elements), COLLADA's
/// column-vector convention: a node's transforms post-multiply in document order.
fn transform(e: Node<'_, '_>) -> Result<Option<Matrix4<f64>>, ColladaProblem> {
    let m = match name(e) {
        "translate" => {
            let v = floats(e, 3)?;
            Matrix4::new_translation(&Vector3::new(v[0], v[1], v[2]))
        }
        "rotate" => {
            let v = floats(e, 4)?;
            let axis = Vector3::new(v[0], v[1], v[2]);
            let Some(axis) = Unit::try_new(axis, 0.0) else {
                return Err(ColladaProblem::ZeroRotateAxis { axis: axis.into() });
            };
            Rotation3::from_axis_angle(&axis, v[3].to_radians()).to_homogeneous()
        }
        "scale" => {
            let v = floats(e, 3)?;
            Matrix4::new_nonuniform_scaling(&Vector3::new(v[0], v[1], v[2]))
        }
        "matrix" => Matrix4::from_row_slice(&floats(e, 16)?),
        "lookat" => {
            let v = floats(e, 9)?;
            let (eye, target, up) = (
                Vector3::new(v[0], v[1], v[2]),
                Vector3::new(v[3], v[4], v[5]),
                Vector3::new(v[6], v[7], v[8]),
            );
            // a camera at the eye looking down its -z at the target, +y towards up
            let z = (eye - target).try_normalize(0.0);
            let x = z.and_then(|z| up.cross(&z).try_normalize(0.0));
            let (Some(z), Some(x)) = (z, x) else {
                return Err(ColladaProblem::DegenerateLookat);
            };
            let y = z.cross(&x);
            let mut m = Matrix4::identity();
            m.fixed_view_mut::<3, 1>(0, 0).copy_from(&x);
            m.fixed_view_mut::<3, 1>(0, 1).copy_from(&y);
            m.fixed_view_mut::<3, 1>(0, 2).copy_from(&z);
            m.fixed_view_mut::<3, 1>(0, 3).copy_from(&eye);
            m
        }
        "skew" => return Err(ColladaProblem::SkewUnsupported),
        _ => return Ok(None),
    };
    Ok(Some(m))
}

fn floats(e: Node<'_, '_>, n: usize) -> Result<Vec<f64>, ColladaProblem> {
    // the first text chunk directly inside the element that is not blank (comments and
    // processing instructions split text; CDATA joins it)
    let text =
        e.children().filter_map(|c| if c.is_text() { c.text() } else { None }).find(|t| !t.trim().is_empty());
    let v = text
        .unwrap_or("")
        .split_whitespace()
        .map(|s| s.parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect::<Option<Vec<f64>>>()
        .ok_or_else(|| ColladaProblem::NotNumbers { element: name(e).to_string() })?;
    if v.len() != n {
        return Err(ColladaProblem::WrongCount { element: name(e).to_string(), got: v.len(), expected: n });
    }
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_prefixed_scenes_and_strips_them() {
        let t = concat!(
            "<?xml version='1.0'?><!DOCTYPE COLLADA><!-- <x> -->",
            "<c:COLLADA xmlns:c='urn:c' k='v>w'><c:asset><c:unit c:meter=' 0.5 '/></c:asset>",
            "<c:library_geometries><c:geometry id='g'/></c:library_geometries>",
            "<c:library_nodes><c:node id='lib'><c:instance_geometry url='#g'/></c:node></c:library_nodes>",
            "<c:library_visual_scenes><c:visual_scene id='vs'><c:node>",
            "<c:translate><!-- t --> 1 2 3</c:translate><c:instance_node url='#lib'/>",
            "</c:node></c:visual_scene></c:library_visual_scenes>",
            "<c:scene><c:instance_visual_scene url='#vs'/></c:scene></c:COLLADA>"
        );
        let scene = read(t).unwrap();
        assert_eq!(scene.unit, 0.5);
        assert_eq!(scene.instances.len(), 1);
        assert_eq!(scene.instances[0].0, "g");
        let expect = Matrix4::new_scaling(0.5) * Matrix4::new_translation(&Vector3::new(1.0, 2.0, 3.0));
        assert_eq!(scene.instances[0].1, expect);
        assert_eq!(
            scene.stripped,
            concat!(
                "<?xml version='1.0'?><!DOCTYPE COLLADA><!-- <x> -->",
                "<c:COLLADA xmlns:c='urn:c' k='v>w'><c:asset><c:unit c:meter=' 0.5 '/></c:asset>",
                "<c:library_geometries><c:geometry id='g'/></c:library_geometries></c:COLLADA>"
            )
        );
        for bad in ["<a>", "<a></b>", "</a>", "<a/><b/>", "<a", "<!-- x", "", "< >", "<a/>"] {
            assert!(read(bad).is_err(), "{bad}");
        }
        assert_eq!(read("<x:a xmlns:x='u'/>").unwrap_err(), ColladaProblem::NotCollada { root: "a".into() });
    }
}
