//! Map files by extension: [`Format::of`] a path, and [`write_map`] / [`read_map`], which
//! hand a table to the CSV writer and reader ([`crate::table`]) or, with the `parquet`
//! feature, to `parquet_io`. Both formats sit below this module; neither knows the other.

use std::path::Path;

use crate::error::{MapError, Result};
use crate::table::{read_csv, write_csv, MapTable};

/// The map file formats, chosen by extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// `.csv`.
    Csv,
    /// `.parquet` (feature `parquet`).
    Parquet,
}

impl Format {
    /// The format of `path`'s extension, or [`MapError::UnknownFormat`] (also for
    /// `.parquet` when the `parquet` feature is off).
    pub fn of(path: &Path) -> Result<Format> {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
        match ext.as_str() {
            "csv" => Ok(Format::Csv),
            "parquet" if cfg!(feature = "parquet") => Ok(Format::Parquet),
            _ => Err(MapError::UnknownFormat {
                path: path.display().to_string(),
                extension: ext,
                parquet: if cfg!(feature = "parquet") {
                    " or .parquet"
                } else {
                    "; .parquet needs faultline built with the `parquet` feature"
                },
            }),
        }
    }
}

/// Writes `table` to `path` in the format of its extension (`.csv`, `.parquet`).
pub fn write_map(table: &MapTable, path: &Path) -> Result<()> {
    let format = Format::of(path)?;
    let name = path.display().to_string();
    let file = std::fs::File::create(path).map_err(|source| MapError::Io { path: name.clone(), source })?;
    match format {
        Format::Csv => write_csv(table, std::io::BufWriter::new(file)).map_err(|e| match e {
            MapError::Io { source, .. } => MapError::Io { path: name, source },
            e => e,
        }),
        #[cfg(feature = "parquet")]
        Format::Parquet => crate::parquet_io::write_parquet(table, file, &name),
        #[cfg(not(feature = "parquet"))]
        Format::Parquet => unreachable!("Format::of refuses .parquet without the feature"),
    }
}

/// Reads a map file in the format of its extension (`.csv`, `.parquet`).
pub fn read_map(path: &Path) -> Result<MapTable> {
    match Format::of(path)? {
        Format::Csv => read_csv(path),
        #[cfg(feature = "parquet")]
        Format::Parquet => crate::parquet_io::read_parquet(path),
        #[cfg(not(feature = "parquet"))]
        Format::Parquet => unreachable!("Format::of refuses .parquet without the feature"),
    }
}
