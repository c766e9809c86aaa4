//! The grid of hand positions (three axes, x fastest) and the deterministic shards that
//! split it into contiguous blocks for N independent jobs.

use std::fmt;
use std::ops::Range;

use crate::error::{MapError, Result};

/// Most grid points a map may have (the product of the three counts).
pub const MAX_POINTS: usize = 1 << 40;

/// One axis of the grid: `count` equally spaced values from `start` to `end` inclusive
/// (m, base frame). Written `START:END:COUNT`; with `count == 1` only `start` is used.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridAxis {
    /// First value, m.
    pub start: f64,
    /// Last value, m (reached exactly when `count > 1`).
    pub end: f64,
    /// Number of values, at least 1.
    pub count: usize,
}

impl GridAxis {
    /// Parses `START:END:COUNT` (finite numbers, COUNT ≥ 1) for axis `x`.
    ///
    /// ```
    /// use faultline_maps::GridAxis;
    /// let a = GridAxis::parse("0.2:0.7:6").unwrap();
    /// assert_eq!((a.count, a.value(0), a.value(5)), (6, 0.2, 0.7));
    /// assert!(GridAxis::parse("0.2:0.7").is_err());
    /// ```
    pub fn parse(text: &str) -> Result<GridAxis> {
        GridAxis::parse_named(text, 'x')
    }

    /// [`GridAxis::parse`] with the axis name (`x`, `y`, `z`) the error reports.
    pub fn parse_named(text: &str, axis: char) -> Result<GridAxis> {
        let bad =
            |problem: &str| MapError::BadAxis { axis, text: text.to_string(), problem: problem.to_string() };
        let parts: Vec<&str> = text.split(':').map(str::trim).collect();
        if parts.len() != 3 {
            return Err(bad(&format!("{} ':'-separated fields, need 3", parts.len())));
        }
        let number = |s: &str, what: &str| -> Result<f64> {
            let v: f64 = s.parse().map_err(|_| bad(&format!("{what} '{s}' is not a number")))?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(bad(&format!("{what} {v} is not finite")))
            }
        };
        let start = number(parts[0], "START")?;
        let end = number(parts[1], "END")?;
        let count: usize =
            parts[2].parse().map_err(|_| bad(&format!("COUNT '{}' is not a whole number", parts[2])))?;
        if count == 0 {
            return Err(bad("COUNT must be at least 1"));
        }
        Ok(GridAxis { start, end, count })
    }

    /// The i-th value (m): `start + i (end − start)/(count − 1)`, `end` exactly at the
    /// last index, `start` when `count == 1`.
    pub fn value(&self, i: usize) -> f64 {
        if self.count <= 1 || i == 0 {
            self.start
        } else if i + 1 == self.count {
            self.end
        } else {
            self.start + i as f64 * (self.end - self.start) / (self.count - 1) as f64
        }
    }
}

impl fmt::Display for GridAxis {
    /// `START:END:COUNT`, the numbers written so that they parse back to the same bits.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:?}:{:?}:{}", self.start, self.end, self.count)
    }
}

/// A grid of hand positions (m, base frame): every combination of the three axes'
/// values, numbered with x fastest: `index = ix + nx (iy + ny iz)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// The x axis.
    pub x: GridAxis,
    /// The y axis.
    pub y: GridAxis,
    /// The z axis.
    pub z: GridAxis,
}

impl Grid {
    /// Parses `X0:X1:NX,Y0:Y1:NY,Z0:Z1:NZ` (at most [`MAX_POINTS`] points).
    ///
    /// ```
    /// use faultline_maps::Grid;
    /// let g = Grid::parse("0:1:3,0:0:1,-1:1:2").unwrap();
    /// assert_eq!(g.len(), 6);
    /// assert_eq!(g.cell(4), [1, 0, 1]);
    /// assert_eq!(g.position(4), [0.5, 0.0, 1.0]);
    /// assert!(Grid::parse("0:1:3,0:0:1").is_err());
    /// ```
    pub fn parse(text: &str) -> Result<Grid> {
        let parts: Vec<&str> = text.split(',').collect();
        if parts.len() != 3 {
            return Err(MapError::BadGrid {
                text: text.to_string(),
                problem: format!("{} comma-separated axes, need 3 (x, y, z)", parts.len()),
            });
        }
        let grid = Grid {
            x: GridAxis::parse_named(parts[0], 'x')?,
            y: GridAxis::parse_named(parts[1], 'y')?,
            z: GridAxis::parse_named(parts[2], 'z')?,
        };
        grid.check().map_err(|problem| MapError::BadGrid { text: text.to_string(), problem })?;
        Ok(grid)
    }

    /// A grid from three axes, checked like [`Grid::parse`] (finite, counts ≥ 1, at most
    /// [`MAX_POINTS`] points).
    pub fn new(x: GridAxis, y: GridAxis, z: GridAxis) -> Result<Grid> {
        let grid = Grid { x, y, z };
        grid.check().map_err(|problem| MapError::BadGrid { text: grid.to_string(), problem })?;
        Ok(grid)
    }

    fn check(&self) -> std::result::Result<(), String> {
        for (name, a) in [('x', &self.x), ('y', &self.y), ('z', &self.z)] {
            if !(a.start.is_finite() && a.end.is_finite()) {
                return Err(format!("axis {name} has a value that is not finite"));
            }
            if a.count == 0 {
                return Err(format!("axis {name} has no points"));
            }
        }
        match self.x.count.checked_mul(self.y.count).and_then(|p| p.checked_mul(self.z.count)) {
            Some(n) if n <= MAX_POINTS => Ok(()),
            _ => Err(format!("more than {MAX_POINTS} points")),
        }
    }

    /// The number of grid points nx · ny · nz.
    #[allow(clippy::len_without_is_empty)] // a grid has at least one point
    pub fn len(&self) -> usize {
        self.x.count * self.y.count * self.z.count
    }

    /// The cell `[ix, iy, iz]` of grid index `index` (x fastest).
    pub fn cell(&self, index: usize) -> [usize; 3] {
        let (nx, ny) = (self.x.count, self.y.count);
        [index % nx, (index / nx) % ny, index / (nx * ny)]
    }

    /// The grid index of cell `[ix, iy, iz]`.
    pub fn index(&self, cell: [usize; 3]) -> usize {
        cell[0] + self.x.count * (cell[1] + self.y.count * cell[2])
    }

    /// The hand position (m, base frame) of grid index `index`.
    pub fn position(&self, index: usize) -> [f64; 3] {
        let [ix, iy, iz] = self.cell(index);
        [self.x.value(ix), self.y.value(iy), self.z.value(iz)]
    }
}

impl fmt::Display for Grid {
    /// `X0:X1:NX,Y0:Y1:NY,Z0:Z1:NZ`, parsing back to the same grid bit for bit.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{},{},{}", self.x, self.y, self.z)
    }
}

/// One of N deterministic slices of a grid: shard k of N holds the contiguous block of
/// indices `[(k−1)·len/N, k·len/N)`, so the N shards cover the grid once, in order, and
/// differ in size by at most one point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// k, 1-based.
    pub index: usize,
    /// N, at least 1.
    pub count: usize,
}

impl Shard {
    /// Parses `K/N` with 1 ≤ K ≤ N.
    ///
    /// ```
    /// use faultline_maps::Shard;
    /// let s = Shard::parse("2/3").unwrap();
    /// assert_eq!(s.indices(10), 3..6);
    /// assert_eq!(Shard::whole().indices(10), 0..10);
    /// assert!(Shard::parse("0/3").is_err() && Shard::parse("4/3").is_err());
    /// ```
    pub fn parse(text: &str) -> Result<Shard> {
        let bad = |problem: &str| MapError::BadShard { text: text.to_string(), problem: problem.to_string() };
        let Some((k, n)) = text.split_once('/') else {
            return Err(bad("no '/'"));
        };
        let k: usize =
            k.trim().parse().map_err(|_| bad(&format!("K '{}' is not a whole number", k.trim())))?;
        let n: usize =
            n.trim().parse().map_err(|_| bad(&format!("N '{}' is not a whole number", n.trim())))?;
        Shard::new(k, n).map_err(|_| bad(&format!("K = {k} is not in 1..={n}")))
    }

    /// Shard `index` of `count` (1 ≤ index ≤ count), or [`MapError::BadShard`].
    pub fn new(index: usize, count: usize) -> Result<Shard> {
        if count == 0 || index == 0 || index > count {
            return Err(MapError::BadShard {
                text: format!("{index}/{count}"),
                problem: format!("K = {index} is not in 1..={count}"),
            });
        }
        Ok(Shard { index, count })
    }

    /// The whole grid: shard 1 of 1.
    pub fn whole() -> Shard {
        Shard { index: 1, count: 1 }
    }

    /// The grid indices of this shard of a grid of `total` points (contiguous, balanced).
    pub fn indices(&self, total: usize) -> Range<usize> {
        let bound = |k: usize| ((k as u128 * total as u128) / self.count.max(1) as u128) as usize;
        bound(self.index.saturating_sub(1))..bound(self.index.min(self.count))
    }
}

impl fmt::Display for Shard {
    /// `K/N`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}
