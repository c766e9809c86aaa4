//! Resolution of mesh file names in robot descriptions: `package://NAME/rest`,
//! `file:///abs`, absolute paths and paths relative to the robot file's folder.
//!
//! A package NAME is looked for, in this order:
//! 1. in each folder of the search path — the caller's folders (`LoadOptions::package_paths`),
//!    then `FAULTLINE_PACKAGE_PATH`, then `ROS_PACKAGE_PATH` (both colon-separated):
//!    the folder itself if it is named NAME or its `package.xml` says `<name>NAME</name>`,
//!    then its subfolder `NAME`, then any folder up to three levels below it whose
//!    `package.xml` names NAME;
//! 2. walking up from the robot file's folder, at most [`MAX_WALK_UP`] folders, never to
//!    the file-system root or the home folder, and no further than the first folder that
//!    holds `.git` (a repository's root): each folder that is named NAME or whose
//!    `package.xml` names NAME, or that holds a subfolder NAME. So a package called `etc`
//!    never resolves to `/etc`.
//!
//! Only the package has to exist: the file inside it is not checked here (a missing mesh
//! is reported when a mesh is actually loaded).

use std::collections::HashMap;
use std::path::{Component, Path, PathBuf};
use std::sync::{Arc, Mutex};

use crate::error::{KinematicsError, Result};

/// How many folders, the robot file's own first, the upward walk looks at.
pub const MAX_WALK_UP: usize = 8;

/// The folders of the upward walk from `start`, nearest first (see the module docs).
fn walk_up(start: &Path) -> Vec<PathBuf> {
    let home = std::env::var_os("HOME").map(PathBuf::from);
    let mut out = Vec::new();
    for folder in start.ancestors().take(MAX_WALK_UP) {
        if folder.parent().is_none() || home.as_deref() == Some(folder) {
            break;
        }
        out.push(folder.to_path_buf());
        if folder.join(".git").exists() {
            break;
        }
    }
    out
}

/// How deep below a search-path folder `package.xml` files are looked for.
const CRAWL_DEPTH: usize = 3;

/// Resolves `package://NAME/...`, `file://` and relative mesh file names to paths.
#[derive(Debug, Clone, Default)]
pub struct PackageResolver {
    /// The robot file whose references are resolved (named in errors).
    source: PathBuf,
    /// The folder relative references are resolved against (the robot file's folder).
    base_dir: PathBuf,
    /// Folders searched for packages, in order (caller's, then the environment's).
    search: Vec<PathBuf>,
    /// The robot file's folder and its ancestors, nearest first.
    ancestors: Vec<PathBuf>,
    /// Packages already looked up (name → folder, or `None` when not found).
    cache: Arc<Mutex<HashMap<String, Option<PathBuf>>>>,
}

impl PackageResolver {
    /// A resolver for the references in the robot file `source`: `extra` folders are
    /// searched first, then those of the environment variables `FAULTLINE_PACKAGE_PATH`
    /// and `ROS_PACKAGE_PATH` (colon-separated), then the folders above `source`.
    ///
    /// ```
    /// use std::path::Path;
    /// use faultline_kinematics::PackageResolver;
    ///
    /// // A package folder `my_meshes` somewhere, and a robot file elsewhere.
    /// let root = std::env::temp_dir().join(format!("faultline-doc-{}", std::process::id()));
    /// std::fs::create_dir_all(root.join("pkgs/my_meshes")).unwrap();
    /// let urdf = root.join("robots/arm/urdf/arm.urdf");
    /// let resolver = PackageResolver::new(&urdf, &[root.join("pkgs")]);
    ///
    /// assert_eq!(resolver.resolve("package://my_meshes/link1.stl").unwrap(),
    ///            root.join("pkgs/my_meshes/link1.stl"));
    /// assert_eq!(resolver.resolve("./meshes/a.stl").unwrap(), root.join("robots/arm/urdf/meshes/a.stl"));
    /// assert_eq!(resolver.resolve("../meshes/a.stl").unwrap(), root.join("robots/arm/urdf/../meshes/a.stl"));
    /// assert_eq!(resolver.resolve("file:///opt/a.stl").unwrap(), Path::new("/opt/a.stl"));
    /// // The mesh file need not exist, but the package must:
    /// assert!(matches!(
    ///     resolver.resolve("package://no_such_package/a.stl"),
    ///     Err(faultline_kinematics::KinematicsError::PackageNotFound { .. })
    /// ));
    /// std::fs::remove_dir_all(&root).unwrap();
    /// ```
    pub fn new(source: &Path, extra: &[PathBuf]) -> Self {
        let mut search: Vec<PathBuf> = extra.to_vec();
        for var in ["FAULTLINE_PACKAGE_PATH", "ROS_PACKAGE_PATH"] {
            if let Some(value) = std::env::var_os(var) {
                search.extend(std::env::split_paths(&value).filter(|p| !p.as_os_str().is_empty()));
            }
        }
        Self::with_search_path(source, search)
    }

    /// A resolver that searches exactly `search` (then the folders above `source`),
    /// ignoring the environment.
    pub fn with_search_path(source: &Path, search: Vec<PathBuf>) -> Self {
        let base_dir = source.parent().map(Path::to_path_buf).unwrap_or_default();
        let start = if base_dir.as_os_str().is_empty() { PathBuf::from(".") } else { base_dir.clone() };
        let start = std::path::absolute(&start).unwrap_or(start);
        let start: PathBuf = start.components().collect();
        let ancestors = walk_up(&start);
        PackageResolver { source: source.to_path_buf(), base_dir, search, ancestors, cache: Arc::default() }
    }

    /// The folders searched for packages, in order: the search path, then the robot
    /// file's folder and its ancestors.
    pub fn searched(&self) -> Vec<PathBuf> {
        self.search.iter().chain(&self.ancestors).cloned().collect()
    }

    /// The folder of package `name`, if it can be found.
    pub fn find_package(&self, name: &str) -> Option<PathBuf> {
        if name.is_empty() || name.contains(['/', '\\']) || name == "." || name == ".." {
            return None;
        }
        if let Ok(cache) = self.cache.lock() {
            if let Some(hit) = cache.get(name) {
                return hit.clone();
            }
        }
        let found = self.search_package(name);
        if let Ok(mut cache) = self.cache.lock() {
            cache.insert(name.to_string(), found.clone());
        }
        found
    }

    fn search_package(&self, name: &str) -> Option<PathBuf> {
        for folder in &self.search {
            if is_package(folder, name) {
                return Some(folder.clone());
            }
            let sub = folder.join(name);
            if sub.is_dir() {
                return Some(sub);
            }
            if let Some(found) = crawl(folder, name, CRAWL_DEPTH) {
                return Some(found);
            }
        }
        for folder in &self.ancestors {
            if is_package(folder, name) {
                return Some(folder.clone());
            }
            let sub = folder.join(name);
            if sub.is_dir() {
                return Some(sub);
            }
        }
        None
    }

    /// The file a mesh reference names: `package://NAME/rest` (NAME found as described
    /// in the module docs), `file:///abs`, an absolute path, or a path relative to the
    /// robot file's folder (`./x`, `../x`, `x`). Fails only when the package is not
    /// found or the URI scheme is not supported; the file itself need not exist.
    pub fn resolve(&self, uri: &str) -> Result<PathBuf> {
        if let Some(rest) = uri.strip_prefix("package://") {
            let (package, rel) = rest.split_once('/').unwrap_or((rest, ""));
            return match self.find_package(package) {
                Some(dir) => Ok(clean(&dir.join(rel))),
                None => Err(KinematicsError::PackageNotFound {
                    path: self.source.clone(),
                    uri: uri.to_string(),
                    package: package.to_string(),
                    searched: self
                        .searched()
                        .iter()
                        .map(|p| p.display().to_string())
                        .collect::<Vec<_>>()
                        .join(", "),
                }),
            };
        }
        if let Some(rest) = uri.strip_prefix("file://") {
            let rest = rest.strip_prefix("localhost").filter(|r| r.starts_with('/')).unwrap_or(rest);
            return Ok(self.local(rest));
        }
        if let Some((scheme, _)) = uri.split_once("://") {
            if !scheme.is_empty() && scheme.chars().all(|c| c.is_ascii_alphanumeric() || "+-.".contains(c)) {
                return Err(KinematicsError::UnsupportedUri {
                    path: self.source.clone(),
                    uri: uri.to_string(),
                    scheme: scheme.to_string(),
                });
            }
        }
        Ok(self.local(uri))
    }

    fn local(&self, file: &str) -> PathBuf {
        let p = Path::new(file);
        if p.is_absolute() {
            clean(p)
        } else {
            clean(&self.base_dir.join(p))
        }
    }
}

/// Drops `.` components (keeps `..`: lexical removal is wrong across symbolic links).
fn clean(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for (i, c) in p.components().enumerate() {
        if c == Component::CurDir && i > 0 {
            continue;
        }
        out.push(c);
    }
    out
}

/// Whether `folder` is package `name`: named so, or its `package.xml` says so.
fn is_package(folder: &Path, name: &str) -> bool {
    (folder.file_name().is_some_and(|f| f == name) && folder.is_dir()) || manifest_names(folder, name)
}

/// Whether `folder/package.xml` exists and declares `<name>NAME</name>`.
fn manifest_names(folder: &Path, name: &str) -> bool {
    let Ok(text) = std::fs::read_to_string(folder.join("package.xml")) else {
        return false;
    };
    package_xml_name(&text).is_some_and(|n| n == name)
}

/// The `<name>` of a `package.xml` (comments skipped).
fn package_xml_name(text: &str) -> Option<&str> {
    let mut rest = text;
    loop {
        let open = rest.find('<')?;
        rest = &rest[open..];
        if let Some(after) = rest.strip_prefix("<!--") {
            let end = after.find("-->")?;
            rest = &after[end + 3..];
        } else if let Some(after) = rest.strip_prefix("<name>") {
            let end = after.find("</name>")?;
            return Some(after[..end].trim());
        } else {
            rest = &rest[1..];
        }
    }
}

/// A folder at most `depth` levels below `folder` whose `package.xml` names `name`
/// (sub-folders visited in name order, hidden ones skipped).
fn crawl(folder: &Path, name: &str, depth: usize) -> Option<PathBuf> {
    if depth == 0 {
        return None;
    }
    let mut subs: Vec<PathBuf> = std::fs::read_dir(folder)
        .ok()?
        .filter_map(|e| e.ok())
        .filter(|e| e.file_type().is_ok_and(|t| t.is_dir()))
        .filter(|e| !e.file_name().to_string_lossy().starts_with('.'))
        .map(|e| e.path())
        .collect();
    subs.sort();
    for sub in &subs {
        if manifest_names(sub, name) {
            return Some(sub.clone());
        }
    }
    subs.iter().find_map(|sub| crawl(sub, name, depth - 1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn package_xml_name_skips_comments() {
        let xml = "<?xml version=\"1.0\"?>\n<package format=\"3\">\n  <!-- <name>old</name> -->\n  <name> new_pkg </name>\n</package>";
        assert_eq!(package_xml_name(xml), Some("new_pkg"));
        assert_eq!(package_xml_name("<package><nam>x</nam></package>"), None);
        assert_eq!(package_xml_name("<name>unterminated"), None);
        assert_eq!(package_xml_name("<!-- never closed <name>x</name>"), None);
    }

    #[test]
    fn clean_drops_dots_but_keeps_parents() {
        assert_eq!(clean(Path::new("a/./b/../c")), PathBuf::from("a/b/../c"));
        assert_eq!(clean(Path::new("./x")), PathBuf::from("./x"));
    }

    #[test]
    fn unsupported_scheme_is_an_error() {
        let r = PackageResolver::with_search_path(Path::new("/r/u.urdf"), vec![]);
        assert!(matches!(
            r.resolve("http://example.com/a.stl"),
            Err(KinematicsError::UnsupportedUri { scheme, .. }) if scheme == "http"
        ));
        assert_eq!(r.resolve("mesh.stl").unwrap(), PathBuf::from("/r/mesh.stl"));
        assert_eq!(r.resolve("/abs/m.stl").unwrap(), PathBuf::from("/abs/m.stl"));
        assert_eq!(r.resolve("file://localhost/abs/m.stl").unwrap(), PathBuf::from("/abs/m.stl"));
        assert!(matches!(r.resolve("package://../x"), Err(KinematicsError::PackageNotFound { .. })));
        assert!(matches!(r.resolve("package://"), Err(KinematicsError::PackageNotFound { .. })));
    }
}
