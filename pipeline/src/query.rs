//! `rockfrag query SQL`: SQL over a finished run's tables (polars SQL).
//!
//! Every `<out>/*.parquet` is registered as a lazy scan under its file stem (`fragilities`,
//! `wall_responses`, `intensity_measures`, …; the columns and units are those of
//! `outputs/README.md`), the query is planned and evaluated by polars, and the result is printed
//! as a table, as CSV, or written atomically to a `.csv` or `.parquet` file. Tables are read, never
//! written. Row order is the query's: without `ORDER BY` polars may return groups and joins in any
//! order, so a query whose output is compared or published should sort.
use anyhow::Context;
use polars::prelude::{CsvWriter, DataFrame, DataType, PolarsError, SerWriter};
use rockfrag_outputs::{Column, ColumnData, Table};
use polars::sql::SQLContext;
use std::path::{Path, PathBuf};

/// How the result is shown.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum QueryOutput {
    /// A formatted table on stdout (every row and column).
    Table,
    /// CSV on stdout.
    Csv,
    /// A `.csv` or `.parquet` file (by extension), written atomically.
    File(PathBuf),
}

/// The tables of the run folder `run`: `(stem, path)` of every `*.parquet`, sorted by name.
pub fn run_tables(run: &Path) -> anyhow::Result<Vec<(String, PathBuf)>> {
    let entries = std::fs::read_dir(run).with_context(|| format!("{}: cannot list the run folder (is it the `--out` of a finished `rockfrag run`?)", run.display()))?;
    let mut tables = Vec::new();
    for e in entries {
        let path = e.with_context(|| format!("{}: cannot list", run.display()))?.path();
        if path.is_file() && path.extension().is_some_and(|x| x == "parquet") {
            if let Some(stem) = path.file_stem().and_then(|s| s.to_str()) {
                tables.push((stem.to_owned(), path.clone()));
            }
        }
    }
    tables.sort();
    if tables.is_empty() {
        anyhow::bail!("{}: no Parquet tables (is it the `--out` of a finished `rockfrag run`?)", run.display());
    }
    Ok(tables)
}

/// Evaluate `sql` over the tables of `run` (module docs).
pub fn query(run: &Path, sql: &str) -> anyhow::Result<DataFrame> {
    let tables = run_tables(run)?;
    let mut ctx = SQLContext::new();
    for (name, path) in &tables {
        ctx.register(name, crate::frames::scan_file(path)?);
    }
    let names = tables.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>().join(", ");
    let fail = |e: PolarsError| anyhow::anyhow!("query `{sql}` over {}: {e}\n(tables: {names})", run.display());
    let lf = ctx.execute(sql).map_err(fail)?;
    lf.collect().map_err(fail)
}

/// `df` as CSV text (header row; floats in shortest round-trip form).
pub fn to_csv(df: &mut DataFrame) -> anyhow::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    CsvWriter::new(&mut bytes).finish(df).context("writing the result as CSV")?;
    Ok(bytes)
}

/// Run the query command: evaluate and show or write the result. Returns what to print.
pub fn run_query(run: &Path, sql: &str, output: &QueryOutput) -> anyhow::Result<String> {
    let mut df = query(run, sql)?;
    match output {
        QueryOutput::Table => Ok(format_table(&df)),
        QueryOutput::Csv => Ok(String::from_utf8_lossy(&to_csv(&mut df)?).into_owned()),
        QueryOutput::File(path) => {
            let bytes = match path.extension().and_then(|x| x.to_str()) {
                Some("csv") => to_csv(&mut df)?,
                Some("parquet") => {
                    // written by rockfrag-outputs, as the run's own tables (Snappy, readable by
                    // `rockfrag show` and any Parquet reader; same result → same bytes)
                    let table = to_table(run, &df, path)?;
                    rockfrag_outputs::table_to_parquet_bytes(&table, path)?
                }
                _ => anyhow::bail!("{}: --out must end in .csv or .parquet", path.display()),
            };
            rockfrag_outputs::write_atomic(path, &bytes)?;
            Ok(format!("{} rows x {} columns -> {}\n", df.height(), df.width(), path.display()))
        }
    }
}

/// `df` as a `rockfrag-outputs` table named by `path`'s stem. A result column named as a column
/// of the run's tables takes that column's unit and description when they agree across tables
/// (so `SELECT median, beta …` keeps `per row (im_unit)` and `1`); other columns (aliases,
/// expressions) have unit "" and say they are query results. Floats stay `f64` bit for bit;
/// integers become `u64` (non-negative, no nulls) or nullable `i64`; text and booleans keep
/// their type; any other type is written as its text.
pub fn to_table(run: &Path, df: &DataFrame, path: &Path) -> anyhow::Result<Table> {
    let mut known: std::collections::BTreeMap<String, Option<(String, String)>> = std::collections::BTreeMap::new();
    for (_, file) in run_tables(run)? {
        let Ok(t) = rockfrag_outputs::read_table(&file) else { continue };
        for Column { name, unit, description, .. } in t.columns {
            let entry = known.entry(name).or_insert_with(|| Some((unit.clone(), description.clone())));
            if entry.as_ref().is_some_and(|(u, d)| *u != unit || *d != description) {
                *entry = None;
            }
        }
    }
    let name = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let mut table = Table::new(&name);
    let err = |c: &str, e: PolarsError| anyhow::anyhow!("{}: column `{c}`: {e}", path.display());
    for c in df.columns() {
        let col = c.name().as_str();
        let s = c.as_materialized_series();
        let data = match s.dtype() {
            DataType::Float64 | DataType::Float32 => {
                let ca = s.cast(&DataType::Float64).map_err(|e| err(col, e))?;
                let v: Vec<Option<f64>> = ca.f64().map_err(|e| err(col, e))?.iter().collect();
                if v.iter().all(Option::is_some) { ColumnData::F64(v.into_iter().flatten().collect()) } else { ColumnData::OptF64(v) }
            }
            d if d.is_integer() => {
                let ca = s.cast(&DataType::Int64).map_err(|e| err(col, e))?;
                let v: Vec<Option<i64>> = ca.i64().map_err(|e| err(col, e))?.iter().collect();
                if v.iter().all(|x| x.is_some_and(|x| x >= 0)) { ColumnData::U64(v.into_iter().flatten().map(|x| x as u64).collect()) } else { ColumnData::OptI64(v) }
            }
            DataType::Boolean => {
                let v: Vec<Option<bool>> = s.bool().map_err(|e| err(col, e))?.iter().collect();
                if v.iter().all(Option::is_some) { ColumnData::Bool(v.into_iter().flatten().collect()) } else { ColumnData::OptBool(v) }
            }
            _ => {
                let ca = s.cast(&DataType::String).map_err(|e| err(col, e))?;
                let v: Vec<Option<String>> = ca.str().map_err(|e| err(col, e))?.iter().map(|x| x.map(str::to_owned)).collect();
                if v.iter().all(Option::is_some) { ColumnData::Str(v.into_iter().flatten().collect()) } else { ColumnData::OptStr(v) }
            }
        };
        let (unit, description) = known.get(col).cloned().flatten().unwrap_or_else(|| (String::new(), "rockfrag query result".to_owned()));
        table = table.with(Column::new(col, &unit, &description, data));
    }
    Ok(table)
}

/// `df` formatted as a table with every row and column (polars' `fmt`, no truncation).
pub fn format_table(df: &DataFrame) -> String {
    // polars reads its formatting limits from the environment on every format
    for (var, value) in [("POLARS_FMT_MAX_ROWS", "-1"), ("POLARS_FMT_MAX_COLS", "-1"), ("POLARS_FMT_STR_LEN", "200")] {
        if std::env::var_os(var).is_none() {
            std::env::set_var(var, value);
        }
    }
    format!("{df}\n")
}
