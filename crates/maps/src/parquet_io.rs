//! Parquet map files (feature `parquet`): the CSV's columns with Arrow types (UInt64 for
//! counts and indices, Float64 for numbers, Boolean, Utf8; null for "none"), the settings
//! as the schema's key-value metadata (`format` = [`crate::FORMAT`] plus
//! [`MapMeta::pairs`]), uncompressed. A file reads back bit for bit.

use std::collections::{BTreeMap, HashMap};
use std::fs::File;
use std::path::Path;
use std::sync::Arc;

use arrow_array::builder::{BooleanBuilder, Float64Builder, StringBuilder, UInt64Builder};
use arrow_array::{Array, ArrayRef, BooleanArray, Float64Array, RecordBatch, StringArray, UInt64Array};
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder;
use parquet::arrow::ArrowWriter;

use crate::error::{MapError, Result};
use crate::map::{MapRow, Method};
use crate::table::{csv_header, MapMeta, MapTable, FORMAT};

fn schema(meta: &MapMeta) -> Schema {
    let header = csv_header(meta.dof);
    let fields: Vec<Field> = header
        .iter()
        .map(|name| {
            let (ty, nullable) = match name.as_str() {
                "index" | "ix" | "iy" | "iz" | "loops" => (DataType::UInt64, false),
                "x" | "y" | "z" => (DataType::Float64, false),
                "reachable" => (DataType::Boolean, false),
                "method" => (DataType::Utf8, false),
                "error" => (DataType::Utf8, true),
                _ => (DataType::Float64, true),
            };
            Field::new(name.clone(), ty, nullable)
        })
        .collect();
    let mut md: HashMap<String, String> = meta.pairs().into_iter().map(|(k, v)| (k.to_string(), v)).collect();
    md.insert("format".into(), FORMAT.into());
    Schema::new(fields).with_metadata(md)
}

/// Writes `table` as Parquet to `file`; `name` is the file name errors report.
pub fn write_parquet(table: &MapTable, file: File, name: &str) -> Result<()> {
    let bad =
        |e: &dyn std::fmt::Display| MapError::BadParquet { path: name.to_string(), problem: e.to_string() };
    let dof = table.meta.dof;
    let rows = &table.rows;
    let u = |f: &dyn Fn(&MapRow) -> usize| -> ArrayRef {
        let mut b = UInt64Builder::with_capacity(rows.len());
        rows.iter().for_each(|r| b.append_value(f(r) as u64));
        Arc::new(b.finish())
    };
    let fl = |f: &dyn Fn(&MapRow) -> Option<f64>| -> ArrayRef {
        let mut b = Float64Builder::with_capacity(rows.len());
        rows.iter().for_each(|r| b.append_option(f(r)));
        Arc::new(b.finish())
    };
    let mut columns: Vec<ArrayRef> = vec![
        u(&|r| r.index),
        u(&|r| r.cell[0]),
        u(&|r| r.cell[1]),
        u(&|r| r.cell[2]),
        fl(&|r| Some(r.position[0])),
        fl(&|r| Some(r.position[1])),
        fl(&|r| Some(r.position[2])),
    ];
    let mut reach = BooleanBuilder::with_capacity(rows.len());
    rows.iter().for_each(|r| reach.append_value(r.reachable));
    columns.push(Arc::new(reach.finish()));
    let mut method = StringBuilder::new();
    rows.iter().for_each(|r| method.append_value(r.method.as_str()));
    columns.push(Arc::new(method.finish()));
    columns.push(u(&|r| r.loops));
    columns.push(fl(&|r| r.best));
    columns.push(fl(&|r| r.worst));
    for i in 0..dof {
        columns.push(fl(&|r| r.best_q.as_ref().and_then(|q| q.get(i).copied())));
    }
    for i in 0..dof {
        columns.push(fl(&|r| r.worst_q.as_ref().and_then(|q| q.get(i).copied())));
    }
    let mut error = StringBuilder::new();
    rows.iter().for_each(|r| error.append_option(r.error.as_deref()));
    columns.push(Arc::new(error.finish()));
    let schema = Arc::new(schema(&table.meta));
    let batch = RecordBatch::try_new(schema.clone(), columns).map_err(|e| bad(&e))?;
    let mut writer = ArrowWriter::try_new(file, schema, None).map_err(|e| bad(&e))?;
    writer.write(&batch).map_err(|e| bad(&e))?;
    writer.close().map_err(|e| bad(&e))?;
    Ok(())
}

/// Reads a map Parquet file written by [`write_parquet`].
pub fn read_parquet(path: &Path) -> Result<MapTable> {
    let name = path.display().to_string();
    let bad = |p: String| MapError::BadParquet { path: name.clone(), problem: p };
    let file = File::open(path).map_err(|source| MapError::Io { path: name.clone(), source })?;
    let builder = ParquetRecordBatchReaderBuilder::try_new(file).map_err(|e| bad(e.to_string()))?;
    let md = builder.schema().metadata().clone();
    if md.get("format").map(String::as_str) != Some(FORMAT) {
        return Err(bad(format!("not a faultline map (no format = '{FORMAT}' metadata)")));
    }
    let pairs: BTreeMap<String, String> = md.into_iter().collect();
    let meta = MapMeta::from_pairs(&pairs).map_err(bad)?;
    let header = csv_header(meta.dof);
    let reader = builder.build().map_err(|e| bad(e.to_string()))?;
    let mut rows = Vec::new();
    for batch in reader {
        let batch = batch.map_err(|e| bad(e.to_string()))?;
        let col = |k: usize| -> std::result::Result<&ArrayRef, String> {
            batch.column_by_name(&header[k]).ok_or_else(|| format!("no column '{}'", header[k]))
        };
        let u = |k: usize| -> std::result::Result<&UInt64Array, String> {
            col(k)?
                .as_any()
                .downcast_ref::<UInt64Array>()
                .ok_or_else(|| format!("column '{}' is not UInt64", header[k]))
        };
        let f = |k: usize| -> std::result::Result<&Float64Array, String> {
            col(k)?
                .as_any()
                .downcast_ref::<Float64Array>()
                .ok_or_else(|| format!("column '{}' is not Float64", header[k]))
        };
        let s = |k: usize| -> std::result::Result<&StringArray, String> {
            col(k)?
                .as_any()
                .downcast_ref::<StringArray>()
                .ok_or_else(|| format!("column '{}' is not Utf8", header[k]))
        };
        let mut run = || -> std::result::Result<(), String> {
            let (index, ix, iy, iz, loops) = (u(0)?, u(1)?, u(2)?, u(3)?, u(9)?);
            let (x, y, z, best, worst) = (f(4)?, f(5)?, f(6)?, f(10)?, f(11)?);
            let reach = col(7)?
                .as_any()
                .downcast_ref::<BooleanArray>()
                .ok_or_else(|| "column 'reachable' is not Boolean".to_string())?;
            let method = s(8)?;
            let error = s(12 + 2 * meta.dof)?;
            let bq: Vec<&Float64Array> =
                (0..meta.dof).map(|i| f(12 + i)).collect::<std::result::Result<_, _>>()?;
            let wq: Vec<&Float64Array> =
                (0..meta.dof).map(|i| f(12 + meta.dof + i)).collect::<std::result::Result<_, _>>()?;
            let get = |a: &Float64Array, r: usize| if a.is_null(r) { None } else { Some(a.value(r)) };
            let qs = |cols: &[&Float64Array], r: usize| -> std::result::Result<Option<Vec<f64>>, String> {
                let v: Vec<Option<f64>> = cols.iter().map(|a| get(a, r)).collect();
                if v.iter().all(Option::is_none) {
                    Ok(None)
                } else {
                    v.into_iter()
                        .collect::<Option<Vec<f64>>>()
                        .map(Some)
                        .ok_or_else(|| "a configuration with nulls".into())
                }
            };
            for r in 0..batch.num_rows() {
                rows.push(MapRow {
                    index: index.value(r) as usize,
                    cell: [ix.value(r) as usize, iy.value(r) as usize, iz.value(r) as usize],
                    position: [x.value(r), y.value(r), z.value(r)],
                    reachable: reach.value(r),
                    method: Method::parse(method.value(r))
                        .ok_or_else(|| format!("method '{}' is not self-motion or ik", method.value(r)))?,
                    loops: loops.value(r) as usize,
                    best: get(best, r),
                    worst: get(worst, r),
                    best_q: qs(&bq, r)?,
                    worst_q: qs(&wq, r)?,
                    error: if error.is_null(r) { None } else { Some(error.value(r).to_string()) },
                });
            }
            Ok(())
        };
        run().map_err(&bad)?;
    }
    Ok(MapTable { meta, rows })
}
