//! The MJCF text read with roxmltree into an owned element tree, with every
//! `<include file>` replaced by the children of the included file's `<mujoco>` (paths
//! relative to the including model's folder, as MuJoCo resolves them), include cycles
//! and nesting depth checked.

use std::path::{Path, PathBuf};

use super::problem::MjcfProblem;

/// Nesting depth beyond which the XML is refused.
pub(super) const MAX_DEPTH: usize = 256;
/// Elements beyond which an expanded model is refused (include bombs).
pub(super) const MAX_ELEMENTS: usize = 1_000_000;

/// One XML element: its name, attributes in file order, and child elements.
#[derive(Debug, Clone)]
pub(super) struct Node {
    pub(super) name: String,
    pub(super) attrs: Vec<(String, String)>,
    pub(super) children: Vec<Node>,
    /// 1-based line in the file it came from.
    pub(super) line: u32,
}

impl Node {
    pub(super) fn attr(&self, key: &str) -> Option<&str> {
        self.attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }

    /// `<kind name="…">` or `<kind> at line L`, for errors.
    pub(super) fn describe(&self) -> String {
        match self.attr("name") {
            Some(n) => format!("<{} name=\"{}\">", self.name, crate::error::one_line(n)),
            None => format!("<{}> at line {}", self.name, self.line),
        }
    }
}

/// Whether `text` is XML whose root element is `<mujoco>` (the sniff `Robot::load` uses for `.xml`).
pub fn is_mjcf(text: &str) -> bool {
    let mut rest = text.trim_start_matches('\u{feff}');
    loop {
        rest = rest.trim_start();
        if let Some(r) = rest.strip_prefix("<?") {
            rest = r.split_once("?>").map_or("", |(_, r)| r);
        } else if let Some(r) = rest.strip_prefix("<!--") {
            rest = r.split_once("-->").map_or("", |(_, r)| r);
        } else if let Some(r) = rest.strip_prefix("<!") {
            rest = r.split_once('>').map_or("", |(_, r)| r);
        } else if let Some(r) = rest.strip_prefix('<') {
            let name: String =
                r.chars().take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':').collect();
            return name == "mujoco";
        } else {
            return false;
        }
    }
}

/// Parses `text` (read from `path`) into its root `<mujoco>` node with includes expanded.
pub(super) fn parse_tree(text: &str, path: &Path) -> Result<Node, MjcfProblem> {
    let mut count = 0usize;
    let mut stack = vec![path.to_path_buf()];
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    parse_file(text, &dir, &mut stack, &mut count, 0)
}

/// `depth`: the element nesting at the `<include>` that reads this file, so that the
/// limit holds across files (the conversion recurses through all of them).
fn parse_file(
    text: &str,
    dir: &Path,
    stack: &mut Vec<PathBuf>,
    count: &mut usize,
    depth: usize,
) -> Result<Node, MjcfProblem> {
    if depth + nesting_depth(text) > MAX_DEPTH {
        return Err(MjcfProblem::TooDeep { max: MAX_DEPTH });
    }
    let options = roxmltree::ParsingOptions { allow_dtd: true, ..Default::default() };
    let doc = roxmltree::Document::parse_with_options(text, options)
        .map_err(|e| MjcfProblem::Xml { message: crate::error::one_line(&e.to_string()) })?;
    let root = doc.root_element();
    if root.tag_name().name() != "mujoco" {
        return Err(MjcfProblem::RootNotMujoco { root: crate::error::one_line(root.tag_name().name()) });
    }
    convert(&doc, root, dir, stack, count, depth)
}

fn convert(
    doc: &roxmltree::Document,
    node: roxmltree::Node,
    dir: &Path,
    stack: &mut Vec<PathBuf>,
    count: &mut usize,
    depth: usize,
) -> Result<Node, MjcfProblem> {
    *count += 1;
    if *count > MAX_ELEMENTS {
        return Err(MjcfProblem::TooManyElements { max: MAX_ELEMENTS });
    }
    let mut out = Node {
        name: node.tag_name().name().to_string(),
        attrs: node.attributes().map(|a| (a.name().to_string(), a.value().to_string())).collect(),
        children: Vec::new(),
        line: doc.text_pos_at(node.range().start).row,
    };
    for child in node.children().filter(roxmltree::Node::is_element) {
        if child.tag_name().name() == "include" {
            let file = child.attribute("file").ok_or_else(|| MjcfProblem::MissingAttribute {
                element: format!("<include> at line {}", doc.text_pos_at(child.range().start).row),
                attribute: "file",
            })?;
            let resolved = dir.join(file);
            let canonical = resolved.canonicalize().unwrap_or_else(|_| resolved.clone());
            if stack.iter().any(|p| p.canonicalize().unwrap_or_else(|_| p.clone()) == canonical) {
                return Err(MjcfProblem::IncludeCycle {
                    file: file.to_string(),
                    chain: stack.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(" → "),
                });
            }
            if stack.len() > 64 {
                return Err(MjcfProblem::TooDeep { max: 64 });
            }
            let text = crate::read::read_text_limited(&resolved).map_err(|source| {
                MjcfProblem::IncludeUnreadable { file: file.to_string(), resolved: resolved.clone(), source }
            })?;
            stack.push(resolved);
            let included = parse_file(&text, dir, stack, count, depth + 1)?;
            stack.pop();
            out.children.extend(included.children);
        } else {
            out.children.push(convert(doc, child, dir, stack, count, depth + 1)?);
        }
    }
    Ok(out)
}

/// The deepest element nesting of `text`, counted from its tags without parsing it (roxmltree
/// recurses), an upper bound that ignores comments' and CDATA's contents poorly but safely.
fn nesting_depth(text: &str) -> usize {
    let bytes = text.as_bytes();
    let (mut depth, mut max) = (0usize, 0usize);
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'<' {
            let next = bytes.get(i + 1).copied();
            let close = text[i..].find('>').map_or(bytes.len(), |e| i + e);
            match next {
                Some(b'/') => depth = depth.saturating_sub(1),
                Some(b'?') | Some(b'!') => {}
                _ => {
                    if close > 0 && bytes.get(close - 1) != Some(&b'/') {
                        depth += 1;
                        max = max.max(depth);
                    }
                }
            }
            i = close + 1;
        } else {
            i += 1;
        }
    }
    max
}
