//! The maps crate's error type: bad input (grid, shard, rotation text; files that are not
//! maps) and merge refusals, each naming the value, file or setting (a command line adds
//! the flag that carried the value).

use faultline_redundancy::RedundancyError;

/// Bad input to, or a refusal of, a map computation, file or merge.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MapError {
    /// One axis of a grid is malformed.
    #[error("grid axis {axis} '{text}': {problem} (write START:END:COUNT, e.g. 0.2:0.7:25)")]
    BadAxis {
        /// `x`, `y` or `z`.
        axis: char,
        /// The axis text as given.
        text: String,
        /// What is wrong with it.
        problem: String,
    },
    /// A grid does not have three comma-separated axes, or has too many points.
    #[error("grid '{text}': {problem}")]
    BadGrid {
        /// The grid text as given.
        text: String,
        /// What is wrong with it.
        problem: String,
    },
    /// A shard `K/N` is malformed or out of range.
    #[error("shard '{text}': {problem} (write K/N with 1 <= K <= N, e.g. 2/8)")]
    BadShard {
        /// The shard text as given.
        text: String,
        /// What is wrong with it.
        problem: String,
    },
    /// A number the map needs is NaN or infinite.
    #[error("{what} is not finite ({value})")]
    NotFinite {
        /// Which input (`rotation quaternion`, `grid x start`, ...).
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// Grid indices outside the grid were asked for.
    #[error("grid indices {start}..{end} lie outside the grid's {len} points")]
    IndicesOutOfRange {
        /// First index asked for.
        start: usize,
        /// One past the last.
        end: usize,
        /// Points in the grid.
        len: usize,
    },
    /// An option is out of its range.
    #[error("invalid option {name} = {value}: {reason}")]
    InvalidOption {
        /// The option.
        name: &'static str,
        /// Its value.
        value: String,
        /// What it must be.
        reason: &'static str,
    },
    /// The cost criterion could not be built.
    #[error("the cost: {message}")]
    Cost {
        /// The builder's error message.
        message: String,
    },
    /// An input or output file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A map file's extension names no format this build reads or writes.
    #[error("{path}: unknown map format '.{extension}' (use .csv{parquet})")]
    UnknownFormat {
        /// The file.
        path: String,
        /// Its extension.
        extension: String,
        /// `" or .parquet"` when the `parquet` feature is on.
        parquet: &'static str,
    },
    /// A map CSV is malformed.
    #[error("{path}: line {line}: {problem}")]
    BadCsv {
        /// The file.
        path: String,
        /// The line, 1-based.
        line: usize,
        /// What is wrong with it.
        problem: String,
    },
    /// A map Parquet file is malformed or cannot be written.
    #[error("{path}: parquet: {problem}")]
    BadParquet {
        /// The file.
        path: String,
        /// What went wrong.
        problem: String,
    },
    /// `map-merge` was given no shard.
    #[error("map-merge needs at least one shard file")]
    NoShards,
    /// Two shards were computed with different settings (grid, robot, cost, ...).
    #[error(
        "{file}: {what} is '{got}' but {first} has '{expected}': shards of different maps cannot be merged"
    )]
    Mismatch {
        /// What differs (`grid`, `robot`, `cost`, ...).
        what: &'static str,
        /// The first shard's file.
        first: String,
        /// Its value.
        expected: String,
        /// The shard that differs.
        file: String,
        /// Its value.
        got: String,
    },
    /// Two shards (or one shard twice) hold the same grid point.
    #[error("grid point {index} is in both {first} and {second}: the shards overlap")]
    Duplicate {
        /// The grid index.
        index: usize,
        /// One file holding it.
        first: String,
        /// The other.
        second: String,
    },
    /// Grid points held by no shard.
    #[error("{count} of the grid's {len} points are in no shard (the first is index {first_missing}): a shard is missing")]
    Missing {
        /// How many points are missing.
        count: usize,
        /// Points in the grid.
        len: usize,
        /// The smallest missing index.
        first_missing: usize,
    },
    /// A redundancy-layer error that is not a per-point failure (bad options, wrong task).
    #[error(transparent)]
    Redundancy(#[from] RedundancyError),
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, MapError>;
