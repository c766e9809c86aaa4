//! The COLLADA scene graph: which geometries a DAE file's visual scene instantiates, and
//! where. Crate-internal.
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

/// Deepest node nesting (through `<node>` and `<instance_node>`) accepted.
const MAX_DEPTH: usize = 64;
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

struct Element<'a> {
    /// Local name (any namespace prefix removed).
    name: &'a str,
    /// The text after the name inside the start tag.
    attrs: &'a str,
    /// The first text chunk directly inside the element.
    text: &'a str,
    children: Vec<usize>,
    /// Byte span of the whole element, start tag to end tag.
    span: (usize, usize),
}

/// Reads the scene of COLLADA text; errors are messages for [`crate::MomentsError::Parse`].
pub(crate) fn read(text: &str) -> Result<Scene, String> {
    let els = parse_tree(text)?;
    let root = &els[0];
    if root.name != "COLLADA" {
        return Err(format!("root element is <{}>, not <COLLADA>", root.name));
    }
    let child = |e: usize, name: &str| els[e].children.iter().copied().find(|&c| els[c].name == name);
    let unit = match child(0, "asset").and_then(|a| child(a, "unit")) {
        Some(u) => match attr(els[u].attrs, "meter") {
            Some(v) => {
                let m: f64 = v.trim().parse().map_err(|_| format!("<unit meter=\"{v}\"> is not a number"))?;
                if !(m.is_finite() && m > 0.0) {
                    return Err(format!("<unit meter=\"{v}\"> must be finite and positive"));
                }
                m
            }
            None => 1.0,
        },
        None => 1.0,
    };
    let mut ids: HashMap<&str, usize> = HashMap::new();
    for (i, e) in els.iter().enumerate() {
        if let Some(id) = attr(e.attrs, "id") {
            ids.entry(id).or_insert(i);
        }
    }
    let top_level: Vec<usize> = els[0].children.clone();
    let visual_scene = match child(0, "scene").and_then(|s| child(s, "instance_visual_scene")) {
        Some(ivs) => {
            let url = attr(els[ivs].attrs, "url").unwrap_or("");
            Some(lookup(&ids, url, "instance_visual_scene")?)
        }
        // No <scene>: the first visual scene, if any.
        None => top_level
            .iter()
            .filter(|&&c| els[c].name == "library_visual_scenes")
            .flat_map(|&c| els[c].children.iter().copied())
            .find(|&c| els[c].name == "visual_scene"),
    };
    let mut instances = Vec::new();
    if let Some(vs) = visual_scene {
        let m = Matrix4::new_nonuniform_scaling(&Vector3::repeat(unit));
        let mut stack: Vec<(usize, Matrix4<f64>, usize)> =
            els[vs].children.iter().rev().filter(|&&c| els[c].name == "node").map(|&c| (c, m, 1)).collect();
        while let Some((node, parent, depth)) = stack.pop() {
            if depth > MAX_DEPTH {
                return Err(format!("nodes nested deeper than {MAX_DEPTH} (or a cyclic <instance_node>)"));
            }
            let mut placement = parent;
            for &c in &els[node].children {
                if let Some(t) = transform(&els[c])? {
                    placement *= t;
                }
            }
            let mut below = Vec::new();
            for &c in &els[node].children {
                match els[c].name {
                    "node" => below.push(c),
                    "instance_node" => {
                        below.push(lookup(&ids, attr(els[c].attrs, "url").unwrap_or(""), "instance_node")?)
                    }
                    "instance_geometry" => {
                        let url = attr(els[c].attrs, "url").unwrap_or("");
                        let Some(id) = url.strip_prefix('#') else {
                            return Err(format!("<instance_geometry url=\"{url}\">: only local references (#id) are supported"));
                        };
                        if instances.len() >= MAX_INSTANCES {
                            return Err(format!("more than {MAX_INSTANCES} geometry instances"));
                        }
                        if !placement.iter().all(|v| v.is_finite()) {
                            return Err(format!("the placement of geometry '{id}' is not finite"));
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
    for &c in &top_level {
        if matches!(els[c].name, "library_visual_scenes" | "library_nodes" | "scene") {
            let (start, end) = els[c].span;
            stripped.push_str(&text[at..start]);
            at = end;
        }
    }
    stripped.push_str(&text[at..]);
    Ok(Scene { instances, unit, stripped })
}

fn lookup(ids: &HashMap<&str, usize>, url: &str, what: &str) -> Result<usize, String> {
    let id = url
        .strip_prefix('#')
        .ok_or_else(|| format!("<{what} url=\"{url}\">: only local references (#id) are supported"))?;
    ids.get(id).copied().ok_or_else(|| format!("<{what} url=\"{url}\">: no element has id '{id}'"))
}

/// The matrix of a node's transform element (`None` for other elements), COLLADA's
/// column-vector convention: a node's transforms post-multiply in document order.
fn transform(e: &Element<'_>) -> Result<Option<Matrix4<f64>>, String> {
    let m = match e.name {
        "translate" => {
            let v = floats(e, 3)?;
            Matrix4::new_translation(&Vector3::new(v[0], v[1], v[2]))
        }
        "rotate" => {
            let v = floats(e, 4)?;
            let axis = Vector3::new(v[0], v[1], v[2]);
            let Some(axis) = Unit::try_new(axis, 0.0) else {
                return Err(format!("<rotate> axis {axis:?} is zero"));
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
                return Err("<lookat> is degenerate".into());
            };
            let y = z.cross(&x);
            let mut m = Matrix4::identity();
            m.fixed_view_mut::<3, 1>(0, 0).copy_from(&x);
            m.fixed_view_mut::<3, 1>(0, 1).copy_from(&y);
            m.fixed_view_mut::<3, 1>(0, 2).copy_from(&z);
            m.fixed_view_mut::<3, 1>(0, 3).copy_from(&eye);
            m
        }
        "skew" => return Err("<skew> node transforms are not supported".into()),
        _ => return Ok(None),
    };
    Ok(Some(m))
}

fn floats(e: &Element<'_>, n: usize) -> Result<Vec<f64>, String> {
    let v = e
        .text
        .split_whitespace()
        .map(|s| s.parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect::<Option<Vec<f64>>>()
        .ok_or_else(|| format!("<{}> holds something other than finite numbers", e.name))?;
    if v.len() != n {
        return Err(format!("<{}> holds {} numbers, not {n}", e.name, v.len()));
    }
    Ok(v)
}

/// The element tree of XML text (element 0 is the root); comments, processing
/// instructions, declarations and CDATA are skipped. Lenient, but never accepts unbalanced
/// tags; never panics.
fn parse_tree(s: &str) -> Result<Vec<Element<'_>>, String> {
    let mut els: Vec<Element<'_>> = Vec::new();
    let mut stack: Vec<usize> = Vec::new();
    let mut i = 0;
    while i < s.len() {
        let lt = match s[i..].find('<') {
            Some(k) => i + k,
            None => s.len(),
        };
        if lt > i {
            if let Some(&top) = stack.last() {
                if els[top].text.trim().is_empty() {
                    els[top].text = &s[i..lt];
                }
            }
        }
        if lt == s.len() {
            break;
        }
        let rest = &s[lt..];
        let skip = [("<!--", "-->"), ("<![CDATA[", "]]>"), ("<?", "?>"), ("<!", ">")]
            .iter()
            .find(|(open, _)| rest.starts_with(open));
        if let Some((open, close)) = skip {
            let end = rest[open.len()..].find(close).ok_or_else(|| format!("unterminated {open}"))?;
            i = lt + open.len() + end + close.len();
            continue;
        }
        let gt = lt + tag_end(rest).ok_or("unterminated tag")?;
        let inner = &s[lt + 1..gt];
        if let Some(name) = inner.strip_prefix('/') {
            let name = local(name.trim());
            let top = stack.pop().ok_or_else(|| format!("unexpected </{name}>"))?;
            if els[top].name != name {
                return Err(format!("</{name}> closes <{}>", els[top].name));
            }
            els[top].span.1 = gt + 1;
        } else {
            let (inner, closed) = match inner.strip_suffix('/') {
                Some(inner) => (inner, true),
                None => (inner, false),
            };
            let name_end = inner.find(char::is_whitespace).unwrap_or(inner.len());
            let name = local(&inner[..name_end]);
            if name.is_empty() {
                return Err("a tag without a name".into());
            }
            let index = els.len();
            match stack.last() {
                Some(&parent) => els[parent].children.push(index),
                None if index > 0 => return Err("more than one root element".into()),
                None => {}
            }
            els.push(Element {
                name,
                attrs: &inner[name_end..],
                text: "",
                children: Vec::new(),
                span: (lt, gt + 1),
            });
            if !closed {
                stack.push(index);
            }
        }
        i = gt + 1;
    }
    if let Some(&open) = stack.last() {
        return Err(format!("<{}> is not closed", els[open].name));
    }
    if els.is_empty() {
        return Err("no XML element".into());
    }
    Ok(els)
}

/// The offset of the `>` closing the tag that starts `tag` (quotes respected).
fn tag_end(tag: &str) -> Option<usize> {
    let mut quote = None;
    for (k, c) in tag.char_indices().skip(1) {
        match (quote, c) {
            (None, '"' | '\'') => quote = Some(c),
            (Some(q), _) if c == q => quote = None,
            (None, '>') => return Some(k),
            _ => {}
        }
    }
    None
}

fn local(name: &str) -> &str {
    name.rsplit(':').next().unwrap_or(name)
}

/// The value of attribute `key` (local name) in the attribute text of a start tag.
fn attr<'a>(attrs: &'a str, key: &str) -> Option<&'a str> {
    let mut rest = attrs;
    loop {
        rest = rest.trim_start();
        let eq = rest.find('=')?;
        let name = rest[..eq].trim();
        let after = rest[eq + 1..].trim_start();
        let quote = after.chars().next().filter(|c| *c == '"' || *c == '\'')?;
        let body = &after[1..];
        let close = body.find(quote)?;
        if local(name) == key {
            return Some(&body[..close]);
        }
        rest = &body[close + 1..];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tree_skips_comments_and_keeps_spans() {
        let t = "<?xml version='1.0'?><!-- <x> --><a k='v>w'><b>1 2</b><c/></a>";
        let els = parse_tree(t).unwrap();
        assert_eq!(els.iter().map(|e| e.name).collect::<Vec<_>>(), ["a", "b", "c"]);
        assert_eq!(attr(els[0].attrs, "k"), Some("v>w"));
        assert_eq!(els[1].text, "1 2");
        assert_eq!(&t[els[0].span.0..els[0].span.1], "<a k='v>w'><b>1 2</b><c/></a>");
        for bad in ["<a>", "<a></b>", "</a>", "<a/><b/>", "<a", "<!-- x", "", "< >"] {
            assert!(parse_tree(bad).is_err(), "{bad}");
        }
    }
}
