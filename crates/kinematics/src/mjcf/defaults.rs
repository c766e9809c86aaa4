//! `<default>` classes: each class holds, per element kind (`geom`, `joint`, `mesh`, …),
//! the attributes it sets, inherited from the class it is nested in (MuJoCo's only
//! inheritance); the top-level `<default>` is class `main`. An element's attributes are
//! its class's, overridden by its own; its class is its `class` attribute, else the
//! `childclass` of the nearest enclosing body that has one, else `main`.

use std::collections::HashMap;

use super::problem::MjcfProblem;
use super::xml::Node;

/// Attributes by (class, element kind).
#[derive(Debug, Default)]
pub(super) struct Defaults {
    classes: HashMap<String, HashMap<String, Vec<(String, String)>>>,
}

impl Defaults {
    /// Reads every `<default>` under the root (nested ones inherit from their parent).
    pub(super) fn read(root: &Node) -> Result<Self, MjcfProblem> {
        let mut d = Defaults::default();
        d.classes.insert("main".into(), HashMap::new());
        // several top-level <default> blocks all add to class main
        for node in root.children.iter().filter(|n| n.name == "default") {
            let class = node.attr("class").unwrap_or("main").to_string();
            if class != "main" && d.classes.contains_key(&class) {
                return Err(MjcfProblem::ClassRepeated { class });
            }
            let inherited = d.classes.get("main").cloned().unwrap_or_default();
            d.add(node, class, inherited, true)?;
        }
        Ok(d)
    }

    fn add(
        &mut self,
        node: &Node,
        class: String,
        mut attrs: HashMap<String, Vec<(String, String)>>,
        top: bool,
    ) -> Result<(), MjcfProblem> {
        if top && class == "main" {
            attrs = self.classes.remove("main").unwrap_or_default();
        }
        for child in node.children.iter().filter(|n| n.name != "default") {
            let entry = attrs.entry(child.name.clone()).or_default();
            for (k, v) in &child.attrs {
                match entry.iter_mut().find(|(ek, _)| ek == k) {
                    Some(slot) => slot.1 = v.clone(),
                    None => entry.push((k.clone(), v.clone())),
                }
            }
        }
        self.classes.insert(class.clone(), attrs.clone());
        for child in node.children.iter().filter(|n| n.name == "default") {
            let name = child.attr("class").ok_or_else(|| MjcfProblem::MissingAttribute {
                element: child.describe(),
                attribute: "class",
            })?;
            if self.classes.contains_key(name) {
                return Err(MjcfProblem::ClassRepeated { class: name.to_string() });
            }
            self.add(child, name.to_string(), attrs.clone(), false)?;
        }
        Ok(())
    }

    /// Whether `class` is defined.
    pub(super) fn has(&self, class: &str) -> bool {
        self.classes.contains_key(class)
    }

    /// The attributes of `node` (of kind `node.name`) under the active class `active`:
    /// the class's defaults overridden by the node's own.
    pub(super) fn resolve(&self, node: &Node, active: &str) -> Result<Attrs, MjcfProblem> {
        let class = node.attr("class").unwrap_or(active);
        let defaults = self.classes.get(class).ok_or_else(|| MjcfProblem::UnknownClass {
            element: node.describe(),
            class: class.to_string(),
        })?;
        let mut attrs: Vec<(String, String)> = defaults.get(&node.name).cloned().unwrap_or_default();
        for (k, v) in &node.attrs {
            match attrs.iter_mut().find(|(ek, _)| ek == k) {
                Some(slot) => slot.1 = v.clone(),
                None => attrs.push((k.clone(), v.clone())),
            }
        }
        Ok(Attrs { element: node.describe(), attrs })
    }
}

/// An element's resolved attributes, with its description for errors.
#[derive(Debug, Clone)]
pub(super) struct Attrs {
    pub(super) element: String,
    pub(super) attrs: Vec<(String, String)>,
}

impl Attrs {
    /// The attributes of `node` as written (no class), for elements that take no defaults.
    pub(super) fn own(node: &Node) -> Self {
        Attrs { element: node.describe(), attrs: node.attrs.clone() }
    }

    pub(super) fn get(&self, key: &str) -> Option<&str> {
        self.attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }

    fn bad(&self, key: &str, value: &str, expected: &'static str) -> MjcfProblem {
        MjcfProblem::BadAttribute {
            element: self.element.clone(),
            attribute: key.to_string(),
            value: crate::error::one_line(value),
            expected,
        }
    }

    /// Finite numbers of attribute `key`, between `min` and `max` of them; `None` when absent.
    pub(super) fn numbers(&self, key: &str, min: usize, max: usize) -> Result<Option<Vec<f64>>, MjcfProblem> {
        let Some(v) = self.get(key) else { return Ok(None) };
        let nums: Vec<f64> = v
            .split_whitespace()
            .map(|s| s.parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect::<Option<Vec<_>>>()
            .ok_or_else(|| self.bad(key, v, "finite numbers"))?;
        if nums.len() < min || nums.len() > max {
            return Err(self.bad(
                key,
                v,
                match (min, max) {
                    (1, 1) => "one number",
                    (3, 3) => "three numbers",
                    (4, 4) => "four numbers",
                    (6, 6) => "six numbers",
                    _ => "a different count of numbers",
                },
            ));
        }
        Ok(Some(nums))
    }

    /// Exactly `N` finite numbers, or `default` when absent.
    pub(super) fn array<const N: usize>(
        &self,
        key: &str,
        default: [f64; N],
    ) -> Result<[f64; N], MjcfProblem> {
        Ok(match self.numbers(key, N, N)? {
            Some(v) => {
                let mut a = [0.0; N];
                a.copy_from_slice(&v);
                a
            }
            None => default,
        })
    }

    /// One finite number, or `default`.
    pub(super) fn number(&self, key: &str, default: f64) -> Result<f64, MjcfProblem> {
        Ok(self.array::<1>(key, [default])?[0])
    }

    /// A boolean (`true`/`false`), `auto` as `None`; absent is `default`.
    pub(super) fn flag(&self, key: &str, default: Option<bool>) -> Result<Option<bool>, MjcfProblem> {
        match self.get(key) {
            None => Ok(default),
            Some("true") => Ok(Some(true)),
            Some("false") => Ok(Some(false)),
            Some("auto") => Ok(None),
            Some(v) => Err(self.bad(key, v, "true, false or auto")),
        }
    }

    /// An integer, or `default`.
    pub(super) fn integer(&self, key: &str, default: i64) -> Result<i64, MjcfProblem> {
        match self.get(key) {
            None => Ok(default),
            Some(v) => v.trim().parse().map_err(|_| self.bad(key, v, "an integer")),
        }
    }
}
