//! Reading input files with a size limit, so that a path such as `/dev/zero` or a huge
//! file is an error instead of reading until memory runs out.

use std::io::Read;
use std::path::Path;

/// The default limit on any file faultline reads (robot files, meshes): 256 MiB.
pub const DEFAULT_MAX_FILE_BYTES: u64 = 256 << 20;

/// The environment variable that sets the limit (bytes; a positive integer).
pub const MAX_FILE_BYTES_VAR: &str = "FAULTLINE_MAX_FILE_BYTES";

/// The limit in force: `FAULTLINE_MAX_FILE_BYTES` if it is a positive integer, else
/// [`DEFAULT_MAX_FILE_BYTES`].
pub fn max_file_bytes() -> u64 {
    std::env::var(MAX_FILE_BYTES_VAR)
        .ok()
        .and_then(|v| v.trim().parse().ok())
        .filter(|&v| v > 0)
        .unwrap_or(DEFAULT_MAX_FILE_BYTES)
}

/// The bytes of the file at `path`, or an I/O error of kind
/// [`std::io::ErrorKind::FileTooLarge`] when it holds more than [`max_file_bytes`] (a
/// device that never ends, such as `/dev/zero`, is cut at the limit and refused).
///
/// ```
/// let path = std::env::temp_dir().join(format!("faultline-read-{}.txt", std::process::id()));
/// std::fs::write(&path, "abc").unwrap();
/// assert_eq!(faultline_kinematics::read::read_limited(&path).unwrap(), b"abc");
/// ```
pub fn read_limited(path: &Path) -> std::io::Result<Vec<u8>> {
    let limit = max_file_bytes();
    let file = std::fs::File::open(path)?;
    if file.metadata().is_ok_and(|m| m.is_file() && m.len() > limit) {
        return Err(too_large(limit));
    }
    let mut bytes = Vec::new();
    file.take(limit + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(too_large(limit));
    }
    Ok(bytes)
}

/// [`read_limited`] as UTF-8 text (an [`std::io::ErrorKind::InvalidData`] error otherwise).
pub fn read_text_limited(path: &Path) -> std::io::Result<String> {
    String::from_utf8(read_limited(path)?)
        .map_err(|_| std::io::Error::new(std::io::ErrorKind::InvalidData, "the file is not UTF-8 text"))
}

fn too_large(limit: u64) -> std::io::Error {
    std::io::Error::new(
        std::io::ErrorKind::FileTooLarge,
        format!("the file is larger than the limit of {limit} bytes (set {MAX_FILE_BYTES_VAR} to change it)"),
    )
}
