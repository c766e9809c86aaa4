//! The page: one HTML file with three.js (vendored, `assets/three/`), the viewer's script
//! and style (`assets/view/`) and the scene as JSON, all inline — it opens from disk with
//! no network.

use base64::Engine as _;

use super::Scene;
use crate::error::{Error, Result};

/// three.js r160's single-module build (see `assets/three/SOURCE.md`).
const THREE: &str = include_str!("../../assets/three/three.module.min.js");
/// three.js's OrbitControls addon (imports `three`).
const ORBIT_CONTROLS: &str = include_str!("../../assets/three/OrbitControls.js");
/// The page's skeleton, with `{{...}}` slots.
const TEMPLATE: &str = include_str!("../../assets/view/view.html");
/// The page's style.
const STYLE: &str = include_str!("../../assets/view/view.css");
/// The viewer (an ES module importing `three` and the OrbitControls addon).
const VIEWER: &str = include_str!("../../assets/view/view.js");

/// The id of the `<script type="application/json">` element holding the scene.
pub const SCENE_ID: &str = "faultline-scene";

/// A module's source as a `data:` URL for the import map.
fn data_url(source: &str) -> String {
    format!("data:text/javascript;base64,{}", base64::engine::general_purpose::STANDARD.encode(source))
}

/// The page of `scene`: self-contained HTML (three.js, the viewer and the scene inline).
pub fn page(scene: &Scene) -> Result<String> {
    let json = serde_json::to_string(scene).map_err(|e| Error::Serialize { problem: e.to_string() })?;
    // `<` only occurs inside JSON strings, where \u003c means the same: the script element
    // cannot be closed early by a robot or link name.
    let json = json.replace('<', "\\u003c");
    let importmap = serde_json::json!({
        "imports": {
            "three": data_url(THREE),
            "three/addons/controls/OrbitControls.js": data_url(ORBIT_CONTROLS),
        }
    })
    .to_string();
    let title = format!("faultline view — {}", scene.robot)
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;");
    Ok(TEMPLATE
        .replace("{{TITLE}}", &title)
        .replace("{{STYLE}}", STYLE)
        .replace("{{IMPORTMAP}}", &importmap)
        .replace("{{VIEWER}}", VIEWER)
        .replace("{{SCENE}}", &json))
}

/// The scene JSON embedded in a page written by [`page`] (as text), or `None` if there is none.
pub fn embedded_scene(html: &str) -> Option<&str> {
    let open = format!("<script type=\"application/json\" id=\"{SCENE_ID}\">");
    let start = html.find(&open)? + open.len();
    let len = html[start..].find("</script>")?;
    Some(&html[start..start + len])
}
