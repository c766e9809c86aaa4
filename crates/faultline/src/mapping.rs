//! Workspace maps of a failure cost: computed for a [`MapSpec`] (whole or one shard), with
//! the settings a map file records ([`MapMeta`], its cost as a [`CostKey`]), and map files
//! read and merged with their cost keys in the current form (a map written before the key's
//! names were fixed merges with one written after).

use std::path::Path;

use faultline_maps::{map_points, Grid, MapError, MapMeta, MapOptions, MapTable, Shard};
use faultline_redundancy::TaskKind;
use nalgebra::UnitQuaternion;

use crate::cost::{CostKey, CostSpec};
use crate::error::Result;
use crate::model::Model;

/// What a map is computed from.
#[derive(Debug, Clone, PartialEq)]
pub struct MapSpec {
    /// The grid of tool positions (m, base frame).
    pub grid: Grid,
    /// The tool orientation at every point (base frame).
    pub rotation: UnitQuaternion<f64>,
    /// What the hand keeps.
    pub task: TaskKind,
    /// The failure cost whose best and worst over the self-motion each point holds.
    pub cost: CostSpec,
    /// Which block of the grid to compute.
    pub shard: Shard,
    /// Starts, restarts and the seed.
    pub options: MapOptions,
}

impl MapSpec {
    /// The settings a map of `spec` for `model` records.
    pub fn meta(&self, model: &Model) -> MapMeta {
        let cost = self.cost.key().to_string();
        MapMeta::new(model.chain(), &self.grid, &self.rotation, self.task, &cost, &self.options, self.shard)
    }

    /// Computes the shard's rows (rayon over the points; `progress` is called after each point,
    /// from any thread). A cost that cannot be built for the robot is this call's error.
    pub fn compute(&self, model: &Model, progress: &(dyn Fn() + Sync)) -> Result<MapTable> {
        self.cost.build(model)?;
        // One cost per worker; the link moments are computed once (the model's cache).
        let make_cost = || self.cost.build(model).map_err(|e| MapError::Cost { message: e.to_string() });
        let indices = self.shard.indices(self.grid.len());
        let rows = map_points(
            model.chain(),
            &self.grid,
            &self.rotation,
            self.task,
            make_cost,
            indices,
            &self.options,
            progress,
        )?;
        Ok(MapTable { meta: self.meta(model), rows })
    }
}

/// `table` with its cost key in the current form ([`CostKey::normalize`]).
pub fn upgrade(mut table: MapTable) -> MapTable {
    table.meta.cost = CostKey::normalize(&table.meta.cost);
    table
}

/// Reads a map file (`.csv`, or `.parquet` with the `parquet` feature), its cost key upgraded.
pub fn read(path: &Path) -> Result<MapTable> {
    Ok(upgrade(faultline_maps::read_map(path)?))
}

/// A map from its CSV text (`name` for messages), its cost key upgraded.
pub fn read_csv(text: &str, name: &str) -> Result<MapTable> {
    Ok(upgrade(faultline_maps::read_csv_from(text.as_bytes(), name)?))
}

/// Joins the shards of one map (each with a name for messages), their cost keys upgraded
/// first; the maps layer refuses shards of different maps, overlaps and missing points.
pub fn merge(shards: Vec<(String, MapTable)>) -> Result<MapTable> {
    let shards: Vec<(String, MapTable)> = shards.into_iter().map(|(name, t)| (name, upgrade(t))).collect();
    Ok(faultline_maps::merge(&shards)?)
}
