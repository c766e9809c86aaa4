//! Workspace failure-tolerance maps: `Robot.map` (one shard or the whole grid, rayon over
//! the points with the GIL released), `Map` (columns as numpy arrays, files, pickling by
//! its exact CSV text), `read_map`, `merge_maps`.
//!
//! The rows are `faultline-maps`' and so are bit for bit those of `faultline map` with the
//! same arguments, whatever the shard split or thread count.

use std::path::PathBuf;

use faultline::mapping;
use faultline_maps::{write_csv, write_map, Grid, MapTable};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use crate::convert::{array1, array2};
use crate::errors::Error;

/// A workspace map: for every grid position (with one tool orientation), whether the pose
/// is reachable inside the limits and the best and worst failure cost over every
/// configuration reaching it (self-motion loops for one degree of redundancy, multi-start
/// IK otherwise), with those configurations. Positions m, base frame; costs ρ-units × m².
///
/// ```python
/// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
/// >>> m = robot.map("1:2:2,0:1:2,0:0:1", failure="free-swinging", task="position")
/// >>> m, len(m)
/// (Map(robot='planar3', grid='1.0:2.0:2,0.0:1.0:2,0.0:0.0:1', shard=1/1, points=4, reachable=4), 4)
/// >>> import pickle
/// >>> pickle.loads(pickle.dumps(m)) == m              # bit for bit
/// True
///
/// ```
#[pyclass(module = "faultline", frozen)]
pub struct Map {
    /// The table.
    pub table: MapTable,
}

/// A table's columns as numpy arrays (NaN where a row has no value).
fn columns<'py>(py: Python<'py>, t: &MapTable) -> PyResult<Bound<'py, PyDict>> {
    let rows = &t.rows;
    let n = t.meta.dof;
    let m = rows.len();
    let d = PyDict::new(py);
    let ints = |f: &dyn Fn(&faultline_maps::MapRow) -> usize| -> Py<PyArray1<i64>> {
        PyArray1::from_vec(py, rows.iter().map(|r| f(r) as i64).collect()).unbind()
    };
    d.set_item("index", ints(&|r| r.index))?;
    d.set_item("ix", ints(&|r| r.cell[0]))?;
    d.set_item("iy", ints(&|r| r.cell[1]))?;
    d.set_item("iz", ints(&|r| r.cell[2]))?;
    for (k, name) in ["x", "y", "z"].iter().enumerate() {
        d.set_item(name, array1(py, rows.iter().map(|r| r.position[k]).collect()))?;
    }
    d.set_item("reachable", PyArray1::from_vec(py, rows.iter().map(|r| r.reachable).collect()))?;
    d.set_item("method", rows.iter().map(|r| r.method.as_str()).collect::<Vec<_>>())?;
    d.set_item("loops", ints(&|r| r.loops))?;
    d.set_item("best", array1(py, rows.iter().map(|r| r.best.unwrap_or(f64::NAN)).collect()))?;
    d.set_item("worst", array1(py, rows.iter().map(|r| r.worst.unwrap_or(f64::NAN)).collect()))?;
    let qs = |f: &dyn Fn(&faultline_maps::MapRow) -> Option<&Vec<f64>>| -> Vec<f64> {
        rows.iter().flat_map(|r| f(r).cloned().unwrap_or_else(|| vec![f64::NAN; n])).collect()
    };
    d.set_item("best_q", array2(py, qs(&|r| r.best_q.as_ref()), m, n)?)?;
    d.set_item("worst_q", array2(py, qs(&|r| r.worst_q.as_ref()), m, n)?)?;
    d.set_item("error", rows.iter().map(|r| r.error.clone()).collect::<Vec<_>>())?;
    Ok(d)
}

/// The table's exact CSV text (every f64 round-trips).
fn csv_text(t: &MapTable) -> Result<String, Error> {
    let mut out = Vec::new();
    write_csv(t, &mut out)?;
    String::from_utf8(out).map_err(|e| Error::invalid(e.to_string()))
}

#[pymethods]
impl Map {
    /// Columns as numpy arrays: index, ix, iy, iz (int), x, y, z (m), reachable (bool),
    /// method (`self-motion` or `ik`), loops, best, worst (NaN where none), best_q, worst_q
    /// (rows×n, NaN rows where none), error (str or None). `pandas.DataFrame` takes the
    /// 1-D ones directly.
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
    /// >>> m = robot.map("1:2:2,0:1:2,0:0:1", failure="free-swinging", task="position")
    /// >>> c = m.columns
    /// >>> c["x"].tolist(), c["y"].tolist(), c["method"]
    /// ([1.0, 2.0, 1.0, 2.0], [0.0, 0.0, 1.0, 1.0], ['ik', 'ik', 'ik', 'ik'])
    /// >>> c["best_q"].shape, bool((c["best"] <= c["worst"]).all())
    /// ((4, 3), True)
    ///
    /// ```
    #[getter]
    fn columns<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        columns(py, &self.table)
    }

    /// The settings it was computed with (robot, robot_id, dof, grid, rotation as w,x,y,z,
    /// task, cost, seed, starts, ik_restarts, shard), as text.
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
    /// >>> m = robot.map("1:2:2,0:1:2,0:0:1", failure="free-swinging", task="position")
    /// >>> dict(m.meta)["task"], dict(m.meta)["starts"]
    /// ('position', '16')
    ///
    /// ```
    #[getter]
    fn meta(&self) -> Vec<(&'static str, String)> {
        self.table.meta.pairs()
    }

    /// Grid points held.
    fn __len__(&self) -> usize {
        self.table.rows.len()
    }

    /// Bit-for-bit equality (settings and every f64 by its bits).
    fn __eq__(&self, other: PyRef<'_, Map>) -> bool {
        self.table.bits_eq(&other.table)
    }

    /// Writes the map as CSV (`.csv`; always) or Parquet (`.parquet`; if the extension was
    /// built with the `parquet` feature).
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
    /// >>> m = robot.map("1:2:2,0:1:2,0:0:1", failure="free-swinging", task="position")
    /// >>> m.write("planar3-map.csv")
    /// >>> faultline.read_map("planar3-map.csv") == m
    /// True
    ///
    /// ```
    fn write(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        py.detach(|| write_map(&self.table, &path)).map_err(Error::from)?;
        Ok(())
    }

    /// The map as its CSV text (`# key: value` settings, header, rows).
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
    /// >>> m = robot.map("1:2:2,0:1:2,0:0:1", failure="free-swinging", task="position")
    /// >>> m.to_csv().splitlines()[:2]
    /// ['# faultline-map 1', '# robot: planar3']
    ///
    /// ```
    fn to_csv(&self) -> PyResult<String> {
        Ok(csv_text(&self.table)?)
    }

    /// A map from its CSV text (`to_csv`).
    ///
    /// ```python
    /// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
    /// >>> m = robot.map("1:2:2,0:1:2,0:0:1", failure="free-swinging", task="position")
    /// >>> faultline.Map.from_csv(m.to_csv()) == m
    /// True
    ///
    /// ```
    #[staticmethod]
    fn from_csv(text: &str) -> PyResult<Map> {
        let table = mapping::read_csv(text, "the CSV text").map_err(Error::from)?;
        Ok(Map { table })
    }

    /// Pickled as its exact CSV text (for Dask and multiprocessing).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let text = csv_text(&slf.get().table)?;
        let from_csv = py.get_type::<Map>().getattr("from_csv")?;
        Ok((from_csv, PyTuple::new(py, [text])?))
    }

    fn __repr__(&self) -> String {
        let t = &self.table;
        let reachable = t.rows.iter().filter(|r| r.reachable).count();
        format!(
            "Map(robot='{}', grid='{}', shard={}, points={}, reachable={})",
            t.meta.robot,
            t.meta.grid,
            t.meta.shard,
            t.rows.len(),
            reachable
        )
    }
}

/// Reads a map file (`.csv`, or `.parquet` if built with it) written by `faultline map`,
/// `faultline map-merge` or `Map.write`.
///
/// ```python
/// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
/// >>> m = robot.map("1:2:2,0:1:2,0:0:1", failure="free-swinging", task="position")
/// >>> m.write("planar3-map.csv")
/// >>> len(faultline.read_map("planar3-map.csv"))
/// 4
///
/// ```
#[pyfunction]
fn read_map(py: Python<'_>, path: PathBuf) -> PyResult<Map> {
    let table = py.detach(|| mapping::read(&path)).map_err(Error::from)?;
    Ok(Map { table })
}

/// Joins the shards of one map into the whole (rows sorted by grid index); refuses shards
/// of different maps, overlapping shards and missing points (`MapError`).
///
/// ```python
/// >>> robot = faultline.Robot.load("fixtures/robots/planar3.toml")
/// >>> grid = "1:2:2,0:1:2,0:0:1"
/// >>> shards = [robot.map(grid, failure="free-swinging", task="position", shard=f"{k}/2")
/// ...           for k in (1, 2)]
/// >>> [len(s) for s in shards]
/// [2, 2]
/// >>> faultline.merge_maps(shards) == robot.map(grid, failure="free-swinging", task="position")
/// True
/// >>> faultline.merge_maps(shards[:1])
/// Traceback (most recent call last):
///     ...
/// faultline.MapError: ...
///
/// ```
#[pyfunction]
fn merge_maps(shards: Vec<PyRef<'_, Map>>) -> PyResult<Map> {
    let named: Vec<(String, MapTable)> =
        shards.iter().map(|m| (format!("shard {}", m.table.meta.shard), m.table.clone())).collect();
    Ok(Map { table: mapping::merge(named).map_err(Error::from)? })
}

/// The number of points of a grid text (`X0:X1:NX,Y0:Y1:NY,Z0:Z1:NZ`).
///
/// ```python
/// >>> faultline.grid_size("0.2:0.7:11,-0.4:0.4:17,0.5:0.5:1")
/// 187
///
/// ```
#[pyfunction]
fn grid_size(grid: &str) -> PyResult<usize> {
    Ok(Grid::parse(grid).map_err(Error::from)?.len())
}

/// Adds the map functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Map>()?;
    m.add_function(wrap_pyfunction!(read_map, m)?)?;
    m.add_function(wrap_pyfunction!(merge_maps, m)?)?;
    m.add_function(wrap_pyfunction!(grid_size, m)?)?;
    Ok(())
}
