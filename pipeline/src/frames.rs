//! Reading a run's tables with polars: lazy Parquet scans of `<out>/<table>.parquet`, the joins
//! of run tables with `intensity_measures`, and typed column extraction with errors that name
//! the file and the column.
//!
//! Invariants: reading is exact (Parquet `DOUBLE` → `f64` bit for bit, no re-parsing); row order
//! is the table's own, or explicitly sorted (a join is left-order preserving and re-sorted on a
//! row index, so results never depend on polars' thread count); nulls of a float column read as
//! NaN, of a string column as "" (as the tables write them: `rockfrag-outputs` `OptF64`/`OptStr`).
//! The writer of the tables is not polars but `rockfrag-outputs` (arrow/parquet), which carries
//! each column's `unit`/`description` metadata and byte-identical files.
use anyhow::Context;
use polars::prelude::{col, DataFrame, DataType, JoinType, JoinValidation, LazyFrame, MaintainOrderJoin, PlRefPath, ScanArgsParquet, Series, SortMultipleOptions};
use std::path::{Path, PathBuf};

/// Path of table `name` in the run folder `out`.
pub fn table_path(out: &Path, name: &str) -> PathBuf {
    out.join(format!("{name}.parquet"))
}

/// A lazy scan of the Parquet file `path` (nothing is read until the frame is collected).
pub fn scan_file(path: &Path) -> anyhow::Result<LazyFrame> {
    if !path.is_file() {
        anyhow::bail!("{}: no such table (is it the output folder of a finished `rockfrag run`?)", path.display());
    }
    let source = PlRefPath::try_from_path(path).with_context(|| format!("{}: path is not UTF-8", path.display()))?;
    LazyFrame::scan_parquet(source, ScanArgsParquet::default()).with_context(|| format!("{}: cannot scan", path.display()))
}

/// A lazy scan of table `name` of the run folder `out`.
pub fn scan(out: &Path, name: &str) -> anyhow::Result<LazyFrame> {
    scan_file(&table_path(out, name))
}

/// Table `name` of the run folder `out`, read whole.
pub fn read(out: &Path, name: &str) -> anyhow::Result<Frame> {
    let path = table_path(out, name);
    read_file(&path)
}

/// The Parquet file `path`, read whole.
pub fn read_file(path: &Path) -> anyhow::Result<Frame> {
    let df = scan_file(path)?.collect().with_context(|| format!("{}: cannot read", path.display()))?;
    Ok(Frame { df, name: path.display().to_string() })
}

/// A collected table with the name it is reported under (its file).
#[derive(Debug, Clone)]
pub struct Frame {
    /// The data.
    pub df: DataFrame,
    /// File (or description) named in errors.
    pub name: String,
}

impl Frame {
    /// Collect `lf` under the name `name` (errors name it).
    pub fn collect(lf: LazyFrame, name: &str) -> anyhow::Result<Frame> {
        let df = lf.collect().with_context(|| format!("{name}: cannot evaluate"))?;
        Ok(Frame { df, name: name.to_owned() })
    }

    /// Number of rows.
    pub fn num_rows(&self) -> usize {
        self.df.height()
    }

    fn series(&self, column: &str) -> anyhow::Result<&Series> {
        let c = self.df.column(column).map_err(|_| anyhow::anyhow!("{}: no column `{column}`", self.name))?;
        Ok(c.as_materialized_series())
    }

    /// A numeric column as `f64` (integers converted exactly below 2⁵³; nulls → NaN).
    pub fn f64s(&self, column: &str) -> anyhow::Result<Vec<f64>> {
        let s = self.series(column)?;
        if !s.dtype().is_primitive_numeric() {
            anyhow::bail!("{}: column `{column}` is {}, not numeric", self.name, s.dtype());
        }
        let s = s.cast(&DataType::Float64).with_context(|| format!("{}: column `{column}`", self.name))?;
        let ca = s.f64().with_context(|| format!("{}: column `{column}`", self.name))?;
        Ok(ca.iter().map(|x| x.unwrap_or(f64::NAN)).collect())
    }

    /// An integer column as `Option<i64>` (nulls → `None`).
    pub fn opt_i64s(&self, column: &str) -> anyhow::Result<Vec<Option<i64>>> {
        let s = self.series(column)?;
        if !s.dtype().is_integer() {
            anyhow::bail!("{}: column `{column}` is {}, not an integer", self.name, s.dtype());
        }
        let s = s.cast(&DataType::Int64).with_context(|| format!("{}: column `{column}`", self.name))?;
        let ca = s.i64().with_context(|| format!("{}: column `{column}`", self.name))?;
        Ok(ca.iter().collect())
    }

    /// A string column (nulls → "").
    pub fn strs(&self, column: &str) -> anyhow::Result<Vec<String>> {
        let s = self.series(column)?;
        let ca = s.str().map_err(|_| anyhow::anyhow!("{}: column `{column}` is {}, not a string", self.name, s.dtype()))?;
        Ok(ca.iter().map(|x| x.unwrap_or_default().to_owned()).collect())
    }

    /// A boolean column (a null is an error: the tables write booleans non-null).
    pub fn bools(&self, column: &str) -> anyhow::Result<Vec<bool>> {
        let s = self.series(column)?;
        let ca = s.bool().map_err(|_| anyhow::anyhow!("{}: column `{column}` is {}, not boolean", self.name, s.dtype()))?;
        ca.iter()
            .enumerate()
            .map(|(i, x)| x.ok_or_else(|| anyhow::anyhow!("{}: column `{column}` is null in row {}", self.name, i + 1)))
            .collect()
    }
}

/// `runs` (a lazy scan of `responses` or `wall_responses`) left-joined with the PGA and PGV of
/// `intensity_measures` by `record_id` (many runs to one record; the IM table's `record_id` must be
/// unique), as `pga_g_scaled = pga_g·scale_factor` and `pgv_m_s_scaled = pgv_m_s·scale_factor`,
/// in the runs' row order. A run whose record has no IMs is an error naming the record.
pub fn join_scaled_peaks(out: &Path, runs_table: &str) -> anyhow::Result<Frame> {
    const ROW: &str = "__row";
    let runs = scan(out, runs_table)?.with_row_index(ROW, None);
    let ims = scan(out, "intensity_measures")?.select([col("record_id"), col("pga_g").alias("__pga_g"), col("pgv_m_s").alias("__pgv_m_s")]);
    let joined = runs
        .join_builder()
        .with(ims)
        .left_on([col("record_id")])
        .right_on([col("record_id")])
        .how(JoinType::Left)
        .validate(JoinValidation::ManyToOne)
        .maintain_order(MaintainOrderJoin::Left)
        .finish()
        .sort([ROW], SortMultipleOptions::default())
        .with_columns([
            (col("__pga_g") * col("scale_factor")).alias("pga_g_scaled"),
            (col("__pgv_m_s") * col("scale_factor")).alias("pgv_m_s_scaled"),
        ]);
    let name = format!("{} joined with {}", table_path(out, runs_table).display(), table_path(out, "intensity_measures").display());
    let frame = Frame::collect(joined, &name)?;
    let missing = frame.series("__pga_g")?.is_null();
    if let Some(i) = missing.iter().position(|x| x == Some(true)) {
        let record = frame.strs("record_id")?.swap_remove(i);
        anyhow::bail!("record `{record}` of {runs_table} has no intensity measures ({})", table_path(out, "intensity_measures").display());
    }
    Ok(frame)
}

/// Typed column access shared by a polars [`Frame`] and an in-memory `rockfrag_outputs::Table`
/// (a table built in a test, or not yet written), so the readers of the summary take either.
pub trait Columns {
    /// Number of rows.
    fn rows(&self) -> usize;
    /// A numeric column as `f64` (nulls → NaN).
    fn f64s(&self, column: &str) -> anyhow::Result<Vec<f64>>;
    /// A string column (nulls → "").
    fn strs(&self, column: &str) -> anyhow::Result<Vec<String>>;
}

impl Columns for Frame {
    fn rows(&self) -> usize {
        self.num_rows()
    }
    fn f64s(&self, column: &str) -> anyhow::Result<Vec<f64>> {
        Frame::f64s(self, column)
    }
    fn strs(&self, column: &str) -> anyhow::Result<Vec<String>> {
        Frame::strs(self, column)
    }
}

/// An in-memory table (built in a test, or not yet written) read the way [`Frame`] reads its
/// file: integers as floats, null floats as NaN, null strings as "".
impl Columns for rockfrag_outputs::Table {
    fn rows(&self) -> usize {
        self.num_rows()
    }
    fn f64s(&self, column: &str) -> anyhow::Result<Vec<f64>> {
        use rockfrag_outputs::ColumnData;
        match self.column(column).map(|c| &c.data) {
            Some(ColumnData::F64(v)) => Ok(v.clone()),
            Some(ColumnData::OptF64(v)) => Ok(v.iter().map(|x| x.unwrap_or(f64::NAN)).collect()),
            Some(ColumnData::U64(v)) => Ok(v.iter().map(|&x| x as f64).collect()),
            _ => anyhow::bail!("table `{}` has no float column `{column}`", self.name),
        }
    }
    fn strs(&self, column: &str) -> anyhow::Result<Vec<String>> {
        use rockfrag_outputs::ColumnData;
        match self.column(column).map(|c| &c.data) {
            Some(ColumnData::Str(v)) => Ok(v.clone()),
            Some(ColumnData::OptStr(v)) => Ok(v.iter().map(|x| x.clone().unwrap_or_default()).collect()),
            _ => anyhow::bail!("table `{}` has no string column `{column}`", self.name),
        }
    }
}
