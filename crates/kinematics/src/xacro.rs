//! xacro files (`.xacro`, `.urdf.xacro`) expanded to URDF without ROS: the `xacro` Python
//! package (`pip install xacro`) run as a subprocess — `$FAULTLINE_XACRO` when set (a
//! command, split on whitespace), else `xacro`, else `python3 -m xacro` — with each
//! `NAME:=VALUE` argument, its output parsed as URDF. A command that cannot run is
//! [`XacroProblem::NotInstalled`], naming `pip install xacro`.

use std::path::Path;
use std::process::Command;

use crate::description::{LoadOptions, RobotDescription};
use crate::error::{KinematicsError, Result};

/// The environment variable naming the xacro command.
pub const XACRO_VAR: &str = "FAULTLINE_XACRO";

/// What went wrong expanding a xacro file.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum XacroProblem {
    /// No xacro command could be run.
    #[error("the xacro command could not be run (tried {tried}): install it with `pip install xacro`, or set {XACRO_VAR} to the command")]
    NotInstalled {
        /// The commands tried.
        tried: String,
    },
    /// xacro ran and failed.
    #[error("`{command}` failed ({status}): {stderr}")]
    Failed {
        /// The command run.
        command: String,
        /// Its exit status.
        status: String,
        /// Its error output (one line, cut).
        stderr: String,
    },
    /// An argument is not `NAME=VALUE`.
    #[error("argument '{argument}' is not NAME=VALUE")]
    BadArgument {
        /// The argument as given.
        argument: String,
    },
    /// xacro's output is not UTF-8.
    #[error("the output of `{command}` is not UTF-8 text")]
    NotText {
        /// The command run.
        command: String,
    },
}

/// Whether `path` names a xacro file (`.xacro`, including `.urdf.xacro`).
pub fn is_xacro(path: &Path) -> bool {
    path.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("xacro"))
}

/// The URDF text xacro expands `path` to, with `args` (`NAME=VALUE`, passed as `NAME:=VALUE`),
/// by `$FAULTLINE_XACRO`, else `xacro`, else `python3 -m xacro`.
pub fn expand_xacro(path: &Path, args: &[String]) -> Result<String> {
    let candidates: Vec<Vec<String>> = match std::env::var(XACRO_VAR) {
        Ok(cmd) if !cmd.trim().is_empty() => vec![cmd.split_whitespace().map(str::to_string).collect()],
        _ => vec![vec!["xacro".into()], vec!["python3".into(), "-m".into(), "xacro".into()]],
    };
    run(&candidates, path, args)
}

/// As [`expand_xacro`] with the command given (split on whitespace) instead of looked up.
///
/// ```
/// use faultline_kinematics::{expand_xacro_with, KinematicsError, XacroProblem};
/// let err = expand_xacro_with("/nonexistent/xacro", "arm.urdf.xacro".as_ref(), &[]).unwrap_err();
/// assert!(matches!(err, KinematicsError::Xacro { problem: XacroProblem::NotInstalled { .. }, .. }));
/// assert!(err.to_string().contains("pip install xacro"));
/// ```
pub fn expand_xacro_with(command: &str, path: &Path, args: &[String]) -> Result<String> {
    run(&[command.split_whitespace().map(str::to_string).collect()], path, args)
}

fn run(candidates: &[Vec<String>], path: &Path, args: &[String]) -> Result<String> {
    let bad = |problem| KinematicsError::Xacro { path: path.to_path_buf(), problem };
    let mut mapped = Vec::with_capacity(args.len());
    for a in args {
        match a.split_once('=') {
            Some((name, value)) if !name.is_empty() && !name.contains(':') => {
                mapped.push(format!("{name}:={value}"))
            }
            _ => return Err(bad(XacroProblem::BadArgument { argument: crate::error::one_line(a) })),
        }
    }
    let mut tried = Vec::new();
    for cmd in candidates.iter().filter(|c| !c.is_empty()) {
        let shown = cmd.join(" ");
        let output = Command::new(&cmd[0]).args(&cmd[1..]).arg(path).args(&mapped).output();
        let Ok(output) = output else {
            tried.push(shown);
            continue;
        };
        if !output.status.success() {
            let stderr = String::from_utf8_lossy(&output.stderr);
            // `python3 -m xacro` without the package: the interpreter says so
            if cmd.len() > 1 && stderr.contains("No module named") {
                tried.push(shown);
                continue;
            }
            return Err(bad(XacroProblem::Failed {
                command: shown,
                status: output.status.to_string(),
                stderr: crate::error::one_line(&stderr),
            }));
        }
        return String::from_utf8(output.stdout).map_err(|_| bad(XacroProblem::NotText { command: shown }));
    }
    Err(bad(XacroProblem::NotInstalled { tried: tried.join(", ") }))
}

/// Expands a xacro file and reads the URDF it gives (relative meshes and packages resolved
/// from the xacro file's folder).
#[cfg(feature = "urdf")]
pub fn load_xacro(path: &Path, options: &LoadOptions) -> Result<RobotDescription> {
    let text = expand_xacro(path, &options.xacro_args)?;
    crate::urdf::parse_urdf(&text, path, options)
}

/// Without the `urdf` feature the expanded file cannot be read.
#[cfg(not(feature = "urdf"))]
pub fn load_xacro(path: &Path, _options: &LoadOptions) -> Result<RobotDescription> {
    Err(KinematicsError::FormatDisabled {
        path: path.to_path_buf(),
        format: "URDF (from xacro)",
        feature: "urdf",
    })
}
