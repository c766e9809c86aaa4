//! A map as a table — its settings ([`MapMeta`]) and rows — written to and read from CSV
//! (every f64 in its shortest round-trip form, so a file reads back bit for bit), and the
//! merge of shards into one map.
//!
//! The CSV columns are a contract (add columns, never rename):
//! `index,ix,iy,iz,x,y,z,reachable,method,loops,best,worst,best_q1..best_qn,worst_q1..worst_qn,error`.
//! An empty field is "none". Before the header, lines `# key: value` hold the settings
//! (`pandas.read_csv(path, comment="#")` skips them).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::{BufRead, BufReader, Write};
use std::path::Path;

use faultline_kinematics::Chain;
use faultline_redundancy::TaskKind;
use nalgebra::{Quaternion, UnitQuaternion};

use crate::error::{MapError, Result};
use crate::grid::{Grid, Shard};
use crate::map::{MapOptions, MapRow, Method};

/// The first line of a map CSV, and the `format` key of a map Parquet file.
pub const FORMAT: &str = "faultline-map 1";

/// The settings a map was computed with; shards merge only when all but `shard` agree.
#[derive(Debug, Clone, PartialEq)]
pub struct MapMeta {
    /// The chain's name.
    pub robot: String,
    /// A fingerprint of the chain's kinematics (joints, limits, base and tool), hex.
    pub robot_id: String,
    /// Joints n (the number of `best_q`/`worst_q` columns).
    pub dof: usize,
    /// The grid of target positions (m, base frame).
    pub grid: Grid,
    /// The target tool orientation (base frame), as the quaternion w, x, y, z.
    pub rotation: [f64; 4],
    /// The task: `pose`, `position` or `plane`.
    pub task: String,
    /// The cost in words (free text on one line, e.g. `Σ_i δ̂_i free-swinging path-length`).
    pub cost: String,
    /// The map's seed.
    pub seed: u64,
    /// IK starts per point.
    pub starts: usize,
    /// Inner IK restarts per start.
    pub ik_restarts: usize,
    /// Which shard of the grid the rows are (1/1 for a whole or merged map).
    pub shard: Shard,
}

impl MapMeta {
    /// The settings of a map of `chain` over `grid` with `rotation`, `task`, the cost's
    /// description, `options` and `shard`.
    pub fn new(
        chain: &Chain,
        grid: &Grid,
        rotation: &UnitQuaternion<f64>,
        task: TaskKind,
        cost: &str,
        options: &MapOptions,
        shard: Shard,
    ) -> MapMeta {
        let q = rotation.quaternion();
        MapMeta {
            robot: one_line(&chain.name),
            robot_id: robot_id(chain),
            dof: chain.dof(),
            grid: *grid,
            rotation: [q.w, q.i, q.j, q.k],
            task: task.as_str().to_string(),
            cost: one_line(cost),
            seed: options.seed,
            starts: options.starts,
            ik_restarts: options.ik_restarts,
            shard,
        }
    }

    /// The tool orientation as a unit quaternion.
    pub fn rotation(&self) -> UnitQuaternion<f64> {
        let [w, x, y, z] = self.rotation;
        UnitQuaternion::new_unchecked(Quaternion::new(w, x, y, z))
    }

    /// The settings as `(key, value)` pairs, in file order (what CSV comments and Parquet
    /// key-value metadata hold).
    pub fn pairs(&self) -> Vec<(&'static str, String)> {
        let r = self.rotation;
        vec![
            ("robot", self.robot.clone()),
            ("robot_id", self.robot_id.clone()),
            ("dof", self.dof.to_string()),
            ("grid", self.grid.to_string()),
            ("rotation", format!("{:?},{:?},{:?},{:?}", r[0], r[1], r[2], r[3])),
            ("task", self.task.clone()),
            ("cost", self.cost.clone()),
            ("seed", self.seed.to_string()),
            ("starts", self.starts.to_string()),
            ("ik_restarts", self.ik_restarts.to_string()),
            ("shard", self.shard.to_string()),
        ]
    }

    /// The settings from `(key, value)` pairs ([`MapMeta::pairs`]); `problem` names what is missing or bad.
    pub fn from_pairs(pairs: &BTreeMap<String, String>) -> std::result::Result<MapMeta, String> {
        let get = |k: &str| pairs.get(k).map(String::as_str).ok_or_else(|| format!("no '{k}' setting"));
        let int = |k: &str| -> std::result::Result<u64, String> {
            get(k)?.parse().map_err(|_| format!("setting '{k}' is not a whole number"))
        };
        let rotation: Vec<f64> = get("rotation")?
            .split(',')
            .map(|s| s.trim().parse::<f64>())
            .collect::<std::result::Result<_, _>>()
            .map_err(|_| "setting 'rotation' is not 4 numbers".to_string())?;
        if rotation.len() != 4 || rotation.iter().any(|v| !v.is_finite()) {
            return Err("setting 'rotation' is not 4 finite numbers".into());
        }
        Ok(MapMeta {
            robot: get("robot")?.to_string(),
            robot_id: get("robot_id")?.to_string(),
            dof: int("dof")? as usize,
            grid: Grid::parse(get("grid")?).map_err(|e| e.to_string())?,
            rotation: [rotation[0], rotation[1], rotation[2], rotation[3]],
            task: get("task")?.to_string(),
            cost: get("cost")?.to_string(),
            seed: int("seed")?,
            starts: int("starts")? as usize,
            ik_restarts: int("ik_restarts")? as usize,
            shard: Shard::parse(get("shard")?).map_err(|e| e.to_string())?,
        })
    }
}

/// A fingerprint of a chain's kinematics: FNV-1a (64 bit) of its joints, base and tool as
/// printed by `Debug` (f64 in shortest round-trip form), in hex.
pub fn robot_id(chain: &Chain) -> String {
    let text = format!("{:?}|{:?}|{:?}", chain.joints, chain.base, chain.tool);
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// A map: its settings and its rows (sorted by grid index).
#[derive(Debug, Clone, PartialEq)]
pub struct MapTable {
    /// The settings.
    pub meta: MapMeta,
    /// The rows.
    pub rows: Vec<MapRow>,
}

impl MapTable {
    /// Whether two tables are identical bit for bit (every f64 compared by its bits).
    pub fn bits_eq(&self, other: &MapTable) -> bool {
        let mut a = Vec::new();
        let mut b = Vec::new();
        write_csv(self, &mut a).is_ok() && write_csv(other, &mut b).is_ok() && a == b
    }
}

/// The CSV header for `dof` joints.
pub fn csv_header(dof: usize) -> Vec<String> {
    let mut h: Vec<String> =
        ["index", "ix", "iy", "iz", "x", "y", "z", "reachable", "method", "loops", "best", "worst"]
            .iter()
            .map(|s| s.to_string())
            .collect();
    h.extend((1..=dof).map(|i| format!("best_q{i}")));
    h.extend((1..=dof).map(|i| format!("worst_q{i}")));
    h.push("error".into());
    h
}

fn opt(s: &mut String, v: Option<f64>) {
    if let Some(v) = v {
        let _ = write!(s, "{v:?}");
    }
}

/// A CSV field: quoted (with doubled quotes) when it holds a comma, quote or line break.
fn field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// Writes `table` as CSV: the `# key: value` settings, the header, one line per row.
pub fn write_csv(table: &MapTable, mut out: impl Write) -> Result<()> {
    let io = |source| MapError::Io { path: "the CSV output".into(), source };
    let dof = table.meta.dof;
    let mut s = format!("# {FORMAT}\n");
    for (k, v) in table.meta.pairs() {
        let _ = writeln!(s, "# {k}: {v}");
    }
    s.push_str(&csv_header(dof).join(","));
    s.push('\n');
    out.write_all(s.as_bytes()).map_err(io)?;
    for r in &table.rows {
        s.clear();
        let [x, y, z] = r.position;
        let _ = write!(
            s,
            "{},{},{},{},{x:?},{y:?},{z:?},{},{},{},",
            r.index,
            r.cell[0],
            r.cell[1],
            r.cell[2],
            r.reachable,
            r.method.as_str(),
            r.loops
        );
        opt(&mut s, r.best);
        s.push(',');
        opt(&mut s, r.worst);
        for q in [&r.best_q, &r.worst_q] {
            for i in 0..dof {
                s.push(',');
                opt(&mut s, q.as_ref().and_then(|q| q.get(i).copied()));
            }
        }
        s.push(',');
        if let Some(e) = &r.error {
            s.push_str(&field(&one_line(e)));
        }
        s.push('\n');
        out.write_all(s.as_bytes()).map_err(io)?;
    }
    out.flush().map_err(io)
}

/// Splits one CSV line into fields (double-quoted fields may hold commas and `""`).
fn split_csv(line: &str) -> Vec<String> {
    let mut fields = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', true) => quoted = false,
            ('"', false) if cur.is_empty() => quoted = true,
            (',', false) => fields.push(std::mem::take(&mut cur)),
            (c, _) => cur.push(c),
        }
    }
    fields.push(cur);
    fields
}

/// Reads a map CSV written by [`write_csv`] (settings, header and rows all checked).
pub fn read_csv(path: &Path) -> Result<MapTable> {
    let name = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|source| MapError::Io { path: name.clone(), source })?;
    read_csv_from(BufReader::new(file), &name)
}

/// [`read_csv`] from any reader; `name` is the file name errors report.
pub fn read_csv_from(reader: impl BufRead, name: &str) -> Result<MapTable> {
    let bad = |line: usize, problem: String| MapError::BadCsv { path: name.to_string(), line, problem };
    let mut pairs = BTreeMap::new();
    let mut meta: Option<MapMeta> = None;
    let mut rows = Vec::new();
    let mut width = 0;
    for (k, line) in reader.lines().enumerate() {
        let n = k + 1;
        let line = line.map_err(|source| MapError::Io { path: name.to_string(), source })?;
        let line = line.trim_end_matches('\r');
        if n == 1 {
            if line != format!("# {FORMAT}") {
                return Err(bad(1, format!("not a faultline map (the first line is not '# {FORMAT}')")));
            }
            continue;
        }
        if let Some(c) = line.strip_prefix('#') {
            if meta.is_some() {
                return Err(bad(n, "a '#' line after the header".into()));
            }
            let (key, value) =
                c.split_once(':').ok_or_else(|| bad(n, "a '#' settings line without 'key: value'".into()))?;
            pairs.insert(key.trim().to_string(), value.trim().to_string());
            continue;
        }
        let Some(m) = &meta else {
            let m = MapMeta::from_pairs(&pairs).map_err(|p| bad(n, p))?;
            let want = csv_header(m.dof);
            let got: Vec<String> = split_csv(line);
            if got.len() < want.len() || got[..want.len()] != want[..] {
                return Err(bad(n, format!("the header is not {}", want.join(","))));
            }
            width = got.len();
            meta = Some(m);
            continue;
        };
        if line.is_empty() {
            continue;
        }
        let f = split_csv(line);
        if f.len() != width {
            return Err(bad(n, format!("{} fields, the header has {width}", f.len())));
        }
        rows.push(parse_row(&f, m.dof).map_err(|p| bad(n, p))?);
    }
    let meta = meta.ok_or_else(|| bad(1, "no header line".into()))?;
    Ok(MapTable { meta, rows })
}

fn parse_row(f: &[String], dof: usize) -> std::result::Result<MapRow, String> {
    let int = |i: usize| -> std::result::Result<usize, String> {
        f[i].parse().map_err(|_| format!("column {} '{}' is not a whole number", i + 1, f[i]))
    };
    let num = |i: usize| -> std::result::Result<f64, String> {
        f[i].parse().map_err(|_| format!("column {} '{}' is not a number", i + 1, f[i]))
    };
    let optn = |i: usize| -> std::result::Result<Option<f64>, String> {
        if f[i].is_empty() {
            Ok(None)
        } else {
            num(i).map(Some)
        }
    };
    let qs = |from: usize| -> std::result::Result<Option<Vec<f64>>, String> {
        let v: Vec<Option<f64>> = (from..from + dof).map(optn).collect::<std::result::Result<_, _>>()?;
        if v.iter().all(Option::is_none) {
            Ok(None)
        } else {
            v.into_iter()
                .collect::<Option<Vec<f64>>>()
                .map(Some)
                .ok_or_else(|| "a configuration with empty entries".into())
        }
    };
    Ok(MapRow {
        index: int(0)?,
        cell: [int(1)?, int(2)?, int(3)?],
        position: [num(4)?, num(5)?, num(6)?],
        reachable: match f[7].as_str() {
            "true" => true,
            "false" => false,
            other => return Err(format!("reachable '{other}' is not true or false")),
        },
        method: Method::parse(&f[8]).ok_or_else(|| format!("method '{}' is not self-motion or ik", f[8]))?,
        loops: int(9)?,
        best: optn(10)?,
        worst: optn(11)?,
        best_q: qs(12)?,
        worst_q: qs(12 + dof)?,
        error: if f[12 + 2 * dof].is_empty() { None } else { Some(f[12 + 2 * dof].clone()) },
    })
}

/// Joins shards of one map into the whole map, rows sorted by grid index. `shards` pairs
/// each table with its file name (for messages). Refuses, with a typed error, shards whose
/// settings other than `shard` differ ([`MapError::Mismatch`]: robot, grid, rotation, task,
/// cost, seed, starts), a grid point held twice ([`MapError::Duplicate`]) and points held by
/// none ([`MapError::Missing`]). The result's `shard` is 1/1.
pub fn merge(shards: &[(String, MapTable)]) -> Result<MapTable> {
    let Some((first_name, first)) = shards.first() else {
        return Err(MapError::NoShards);
    };
    let reference = first.meta.pairs();
    for (name, t) in shards {
        for ((key, want), (_, got)) in reference.iter().zip(t.meta.pairs()) {
            if *key != "shard" && *want != got {
                return Err(MapError::Mismatch {
                    what: key,
                    first: first_name.clone(),
                    expected: want.clone(),
                    file: name.clone(),
                    got,
                });
            }
        }
    }
    let len = first.meta.grid.len();
    let mut rows: Vec<(usize, MapRow)> = Vec::new();
    for (k, (name, t)) in shards.iter().enumerate() {
        for r in &t.rows {
            if r.index >= len {
                return Err(MapError::BadCsv {
                    path: name.clone(),
                    line: 0,
                    problem: format!("grid index {} outside the grid's {len} points", r.index),
                });
            }
            rows.push((k, r.clone()));
        }
    }
    rows.sort_by_key(|(k, r)| (r.index, *k));
    for w in rows.windows(2) {
        if w[0].1.index == w[1].1.index {
            return Err(MapError::Duplicate {
                index: w[0].1.index,
                first: shards[w[0].0].0.clone(),
                second: shards[w[1].0].0.clone(),
            });
        }
    }
    if rows.len() < len {
        let first_missing =
            rows.iter().enumerate().find(|(i, (_, r))| r.index != *i).map_or(rows.len(), |(i, _)| i);
        return Err(MapError::Missing { count: len - rows.len(), len, first_missing });
    }
    let rows: Vec<MapRow> = rows.into_iter().map(|(_, r)| r).collect();
    let mut meta = first.meta.clone();
    meta.shard = Shard::whole();
    Ok(MapTable { meta, rows })
}
