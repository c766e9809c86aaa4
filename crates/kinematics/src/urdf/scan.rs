//! A quick scan of the XML text, without parsing it: the nesting depth (checked before
//! urdf-rs, whose reader recurses), the root element and the elements left open, and —
//! after urdf-rs has failed — the first `<geometry>` it could not read, named by its link.
//! Cheap and never failing.

use crate::error::UrdfProblem;

/// What a quick scan of the XML's tags sees: the deepest nesting, the elements left open
/// at the end, and the root element's name.
pub(super) struct XmlShape {
    pub(super) max_depth: usize,
    pub(super) open_at_end: usize,
    pub(super) root: Option<String>,
}

/// Scans the tags of XML text: counts `<x` opens, `</x` and `/>` closes (an upper bound on
/// the nesting depth); skips comments, `<?..?>` and `<!..>`.
pub(super) fn xml_shape(text: &str) -> XmlShape {
    let b = text.as_bytes();
    let (mut depth, mut max, mut i) = (0usize, 0usize, 0usize);
    let mut root = None;
    while i < b.len() {
        if b[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &b[i..];
        if rest.starts_with(b"<!--") {
            i += find(&rest[4..], b"-->").map_or(b.len(), |e| e + 7);
        } else if rest.starts_with(b"<?") || rest.starts_with(b"<!") {
            i += find(rest, b">").map_or(b.len(), |e| e + 1);
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            i += 2;
        } else {
            let end = find(rest, b">").unwrap_or(rest.len());
            if root.is_none() && depth == 0 {
                let name: String = String::from_utf8_lossy(&rest[1..end.min(rest.len())])
                    .chars()
                    .take_while(|c| !c.is_whitespace() && *c != '/' && *c != '>')
                    .take(64)
                    .collect();
                root = Some(name);
            }
            if end == 0 || end == rest.len() || rest[end - 1] != b'/' {
                depth += 1;
                max = max.max(depth);
            }
            i += end.max(1);
        }
    }
    XmlShape { max_depth: max, open_at_end: depth, root }
}

/// The first `<geometry>` that urdf-rs cannot read, as a problem naming its link: empty, or
/// its shape not one of box, cylinder, capsule, sphere, mesh, or missing an attribute that
/// shape needs. A cheap text scan, run only after urdf-rs has failed.
pub(super) fn geometry_problem(text: &str) -> Option<UrdfProblem> {
    const SHAPES: [(&str, &[&str]); 5] = [
        ("box", &["size"]),
        ("cylinder", &["radius", "length"]),
        ("capsule", &["radius", "length"]),
        ("sphere", &["radius"]),
        ("mesh", &["filename"]),
    ];
    let mut at = 0;
    while let Some(k) = text[at..].find("<geometry") {
        let start = at + k;
        at = start + "<geometry".len();
        let after = &text[at..];
        if !after.starts_with(['>', '/', ' ', '\t', '\n', '\r']) {
            continue; // <geometryfoo>
        }
        let before = &text[..start];
        let link = before.rfind("<link").and_then(|l| attribute(&before[l..], "name")).unwrap_or_default();
        let element = match (before.rfind("<collision"), before.rfind("<visual")) {
            (Some(c), Some(v)) if v > c => "visual",
            (Some(_), _) => "collision",
            (None, Some(_)) => "visual",
            (None, None) => "geometry",
        };
        let open_end = after.find('>')?;
        if after[..open_end].trim_end().ends_with('/') {
            return Some(UrdfProblem::EmptyGeometry { link, element });
        }
        let inner = &after[open_end + 1..];
        let inner = &inner[..inner.find("</geometry").unwrap_or(inner.len())];
        let Some(tag) = inner.find('<').map(|t| &inner[t + 1..]) else {
            return Some(UrdfProblem::EmptyGeometry { link, element });
        };
        if tag.starts_with('/') {
            return Some(UrdfProblem::EmptyGeometry { link, element });
        }
        let shape: String =
            tag.chars().take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':').collect();
        let Some((_, needs)) = SHAPES.iter().find(|(name, _)| *name == shape) else {
            return Some(UrdfProblem::UnknownShape { link, element, shape: crate::error::one_line(&shape) });
        };
        let open = &tag[..tag.find('>').unwrap_or(tag.len())];
        if let Some(missing) = needs.iter().find(|a| attribute(open, a).is_none()) {
            return Some(UrdfProblem::ShapeAttributeMissing { link, element, shape, attribute: missing });
        }
    }
    None
}

/// The value of attribute `name` in the start tag at the beginning of `tag` (text up to
/// its `>`), if written `name="…"` or `name='…'`.
fn attribute(tag: &str, name: &str) -> Option<String> {
    let open = &tag[..tag.find('>').unwrap_or(tag.len())];
    let mut from = 0;
    while let Some(k) = open[from..].find(name) {
        let i = from + k;
        from = i + name.len();
        let boundary = i == 0 || open[..i].ends_with(char::is_whitespace);
        let rest = open[from..].trim_start();
        if !boundary || !rest.starts_with('=') {
            continue;
        }
        let rest = rest[1..].trim_start();
        let quote = rest.chars().next().filter(|c| *c == '"' || *c == '\'')?;
        let value = &rest[1..];
        return value.find(quote).map(|e| crate::error::one_line(&value[..e]));
    }
    None
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xml_shape_counts_nesting_open_elements_and_the_root() {
        let s = xml_shape("<robot><link name='a'/><link><visual></visual></link></robot>");
        assert_eq!((s.max_depth, s.open_at_end, s.root.as_deref()), (3, 0, Some("robot")));
        let s = xml_shape("<?xml version='1.0'?><!-- <a><b><c> --><robot/>");
        assert_eq!((s.max_depth, s.open_at_end, s.root.as_deref()), (0, 0, Some("robot")));
        let s = xml_shape("<a><b>");
        assert_eq!((s.max_depth, s.open_at_end, s.root.as_deref()), (2, 2, Some("a")));
        let s = xml_shape("");
        assert_eq!((s.max_depth, s.open_at_end, s.root), (0, 0, None));
        assert_eq!(xml_shape("<").open_at_end, 1);
        assert_eq!(xml_shape("<robot name='x'><link name='a'").open_at_end, 2);
    }
}
