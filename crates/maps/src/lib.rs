//! Workspace failure-tolerance maps for faultline: for every hand position of a grid (with
//! one fixed tool orientation), whether the pose is reachable inside the joint limits and
//! the best and worst failure cost over every configuration that reaches it, with those
//! configurations — computed in parallel, in deterministic shards that N jobs compute
//! apart and [`merge`] joins, written as CSV or (feature `parquet`) Parquet.
//!
//! - [`grid`]: the grid ([`GridAxis`], [`Grid`]: `X0:X1:NX,Y0:Y1:NY,Z0:Z1:NZ`, x fastest) and
//!   its shards ([`Shard`]: `K/N`, contiguous balanced blocks).
//! - [`map`]: [`map_points`] (rayon over the points, feature `parallel`), one point
//!   ([`map_point`]), [`MapOptions`], the rows ([`MapRow`], [`Method`]) and the per-point
//!   seed ([`point_seed`]) that makes every split give the same rows bit for bit.
//! - [`table`]: a map with its settings ([`MapTable`], [`MapMeta`]); CSV ([`write_csv`],
//!   [`read_csv`]); [`merge`] of shards.
//! - `parquet_io` (feature `parquet`): `write_parquet`, `read_parquet`.
//! - [`file`](mod@file): map files by extension ([`Format`], [`write_map`], [`read_map`]), over the
//!   CSV and Parquet modules.
//! - [`error`]: the error type, [`MapError`].
//!
//! Per point: the target is the tool pose at the grid position with the given rotation
//! (base frame). With exactly one degree of redundancy for the task (a 7-joint arm and
//! the pose task, a 3-joint planar arm and the plane task) best and worst are the global
//! extrema over every self-motion loop's arcs inside the limits ([`Method::SelfMotion`]);
//! otherwise over the distinct multi-start IK solutions ([`Method::Ik`]). Either way the
//! best and worst are then polished by gradient projection from them (kept if better).
//!
//! ```
//! use faultline_kinematics::{dh_chain, DhLink};
//! use faultline_maps::{map_points, merge, Grid, MapMeta, MapOptions, MapTable, Shard};
//! use faultline_redundancy::{Manipulability, TaskKind};
//! use nalgebra::UnitQuaternion;
//! let chain = dh_chain("planar3", &[DhLink::revolute(1.0, 0.0, 0.0); 3]).unwrap();
//! let grid = Grid::parse("0.5:2.5:3,0.5:0.5:1,0:0:1").unwrap();
//! let (rot, opts) = (UnitQuaternion::identity(), MapOptions::default());
//! let cost = || Ok(Manipulability::new(TaskKind::Plane));
//! let shard = |k| -> (String, MapTable) {
//!     let s = Shard::new(k, 2).unwrap();
//!     let rows = map_points(&chain, &grid, &rot, TaskKind::Plane, cost, s.indices(grid.len()), &opts, &|| {})
//!         .unwrap();
//!     let meta = MapMeta::new(&chain, &grid, &rot, TaskKind::Plane, "manipulability", &opts, s);
//!     (format!("shard {k}"), MapTable { meta, rows })
//! };
//! let whole = merge(&[shard(2), shard(1)]).unwrap();
//! assert_eq!(whole.rows.len(), 3);
//! assert!(whole.rows.iter().all(|r| r.reachable));
//! ```
//!
//! Units SI (m, rad); positions and orientations in the chain's base (world) frame;
//! joints 1..n in files (`best_q1` is joint 1).
//!
//! The paper's equations here: none of its own — a map applies its measures and the
//! redundancy resolution (the layers below) at every pose of a grid.
//!
//! Features: `parallel` (default; rayon) computes the points on rayon's threads, with the
//! same rows as the serial run; `parquet` (off by default: parquet and arrow add ~110 s
//! to a clean build) reads and writes Parquet map files.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod error;
pub mod file;
pub mod grid;
pub mod map;
#[cfg(feature = "parquet")]
pub mod parquet_io;
pub mod table;

pub use error::{MapError, Result};
pub use file::{read_map, write_map, Format};
pub use grid::{Grid, GridAxis, Shard, MAX_POINTS};
pub use map::{map_point, map_points, point_seed, target_pose, MapOptions, MapRow, Method};
#[cfg(feature = "parquet")]
pub use parquet_io::{read_parquet, write_parquet};
pub use table::{csv_header, merge, read_csv, read_csv_from, robot_id, write_csv, MapMeta, MapTable, FORMAT};
