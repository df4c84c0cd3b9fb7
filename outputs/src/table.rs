//! A column-oriented table whose every column carries a unit and a description.
//!
//! [`Table`] is the one in-memory shape of every analysts' table. It converts to an Arrow
//! [`RecordBatch`] whose field metadata holds `unit` and `description`, so the units travel
//! inside the Parquet file (pyarrow: `schema.field(name).metadata`; polars keeps them on read of
//! the Arrow schema).
use crate::OutputError;
use arrow_array::{
    Array, ArrayRef, BooleanArray, Float64Array, Int64Array, RecordBatch, RecordBatchOptions, StringArray,
    UInt64Array,
};
use arrow_schema::{DataType, Field, Schema};
use std::collections::HashMap;
use std::sync::Arc;

/// Field-metadata key holding a column's unit (`"1"` for dimensionless, `""` for text/ids).
pub const UNIT_KEY: &str = "unit";
/// Field-metadata key holding a column's one-line description.
pub const DESCRIPTION_KEY: &str = "description";

/// The values of one column. `Option` variants are nullable columns.
#[derive(Debug, Clone, PartialEq)]
pub enum ColumnData {
    /// 64-bit floats, never null.
    F64(Vec<f64>),
    /// 64-bit floats, nullable.
    OptF64(Vec<Option<f64>>),
    /// Signed integers, nullable.
    OptI64(Vec<Option<i64>>),
    /// Unsigned integers, never null.
    U64(Vec<u64>),
    /// UTF-8 text, never null.
    Str(Vec<String>),
    /// UTF-8 text, nullable.
    OptStr(Vec<Option<String>>),
    /// Booleans, never null.
    Bool(Vec<bool>),
    /// Booleans, nullable.
    OptBool(Vec<Option<bool>>),
}

impl ColumnData {
    /// Number of rows.
    pub fn len(&self) -> usize {
        match self {
            ColumnData::F64(v) => v.len(),
            ColumnData::OptF64(v) => v.len(),
            ColumnData::OptI64(v) => v.len(),
            ColumnData::U64(v) => v.len(),
            ColumnData::Str(v) => v.len(),
            ColumnData::OptStr(v) => v.len(),
            ColumnData::Bool(v) => v.len(),
            ColumnData::OptBool(v) => v.len(),
        }
    }

    /// True when the column has no rows.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    fn data_type(&self) -> (DataType, bool) {
        match self {
            ColumnData::F64(_) => (DataType::Float64, false),
            ColumnData::OptF64(_) => (DataType::Float64, true),
            ColumnData::OptI64(_) => (DataType::Int64, true),
            ColumnData::U64(_) => (DataType::UInt64, false),
            ColumnData::Str(_) => (DataType::Utf8, false),
            ColumnData::OptStr(_) => (DataType::Utf8, true),
            ColumnData::Bool(_) => (DataType::Boolean, false),
            ColumnData::OptBool(_) => (DataType::Boolean, true),
        }
    }

    fn to_array(&self) -> ArrayRef {
        match self {
            ColumnData::F64(v) => Arc::new(Float64Array::from(v.clone())),
            ColumnData::OptF64(v) => Arc::new(Float64Array::from(v.clone())),
            ColumnData::OptI64(v) => Arc::new(Int64Array::from(v.clone())),
            ColumnData::U64(v) => Arc::new(UInt64Array::from(v.clone())),
            ColumnData::Str(v) => Arc::new(StringArray::from_iter_values(v.iter())),
            ColumnData::OptStr(v) => Arc::new(StringArray::from(v.clone())),
            ColumnData::Bool(v) => Arc::new(BooleanArray::from(v.clone())),
            ColumnData::OptBool(v) => Arc::new(BooleanArray::from(v.clone())),
        }
    }
}

/// One named column with its unit and description.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// Column name (snake_case, unit suffix in the name as well, e.g. `pga_g`).
    pub name: String,
    /// Unit string (`g`, `m/s`, `s`, `1` for dimensionless, empty for identifiers and text).
    pub unit: String,
    /// One-line description.
    pub description: String,
    /// Values.
    pub data: ColumnData,
}

impl Column {
    /// A column from its parts.
    pub fn new(name: &str, unit: &str, description: &str, data: ColumnData) -> Self {
        Column {
            name: name.to_owned(),
            unit: unit.to_owned(),
            description: description.to_owned(),
            data,
        }
    }
}

/// A named table of equal-length columns.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Table name (the Parquet file stem, e.g. `intensity_measures`).
    pub name: String,
    /// Columns in output order.
    pub columns: Vec<Column>,
}

impl Table {
    /// An empty table called `name`.
    pub fn new(name: &str) -> Self {
        Table {
            name: name.to_owned(),
            columns: Vec::new(),
        }
    }

    /// Append a column (builder style).
    pub fn with(mut self, column: Column) -> Self {
        self.columns.push(column);
        self
    }

    /// Number of rows (0 for a table without columns).
    pub fn num_rows(&self) -> usize {
        self.columns.first().map_or(0, |c| c.data.len())
    }

    /// The column called `name`, if any.
    pub fn column(&self, name: &str) -> Option<&Column> {
        self.columns.iter().find(|c| c.name == name)
    }

    /// The Arrow schema, with `unit` and `description` in each field's metadata.
    pub fn schema(&self) -> Schema {
        let fields: Vec<Field> = self
            .columns
            .iter()
            .map(|c| {
                let (data_type, nullable) = c.data.data_type();
                let metadata = HashMap::from([
                    (UNIT_KEY.to_owned(), c.unit.clone()),
                    (DESCRIPTION_KEY.to_owned(), c.description.clone()),
                ]);
                Field::new(&c.name, data_type, nullable).with_metadata(metadata)
            })
            .collect();
        Schema::new_with_metadata(
            fields,
            HashMap::from([(crate::parquet_io::TABLE_NAME_KEY.to_owned(), self.name.clone())]),
        )
    }

    /// Convert to one Arrow record batch, checking that all columns have the same length.
    pub fn to_record_batch(&self) -> Result<RecordBatch, OutputError> {
        let rows = self.num_rows();
        for c in &self.columns {
            if c.data.len() != rows {
                return Err(OutputError::RaggedColumns {
                    table: self.name.clone(),
                    column: c.name.clone(),
                    expected: rows,
                    found: c.data.len(),
                });
            }
        }
        let arrays: Vec<ArrayRef> = self.columns.iter().map(|c| c.data.to_array()).collect();
        // The explicit row count lets a table without columns convert too.
        let options = RecordBatchOptions::new().with_row_count(Some(rows));
        RecordBatch::try_new_with_options(Arc::new(self.schema()), arrays, &options).map_err(|source| {
            OutputError::Arrow {
                table: self.name.clone(),
                source,
            }
        })
    }

    /// Rebuild a table from Arrow batches read back from a file (`path` only names errors).
    pub fn from_record_batches(
        name: &str,
        schema: &Schema,
        batches: &[RecordBatch],
        path: &std::path::Path,
    ) -> Result<Table, OutputError> {
        let mut table = Table::new(name);
        for (index, field) in schema.fields().iter().enumerate() {
            let meta = field.metadata();
            let unit = meta.get(UNIT_KEY).cloned().unwrap_or_default();
            let description = meta.get(DESCRIPTION_KEY).cloned().unwrap_or_default();
            let arrays: Vec<&ArrayRef> = batches.iter().map(|b| b.column(index)).collect();
            let unsupported = || OutputError::UnsupportedType {
                path: path.to_path_buf(),
                column: field.name().clone(),
                data_type: field.data_type().to_string(),
            };
            let data = match (field.data_type(), field.is_nullable()) {
                (DataType::Float64, nullable) => {
                    let values: Vec<Option<f64>> = arrays
                        .iter()
                        .filter_map(|a| a.as_any().downcast_ref::<Float64Array>())
                        .flat_map(|a| a.iter())
                        .collect();
                    if nullable {
                        ColumnData::OptF64(values)
                    } else {
                        ColumnData::F64(values.into_iter().map(|v| v.unwrap_or(f64::NAN)).collect())
                    }
                }
                (DataType::Int64, _) => ColumnData::OptI64(
                    arrays
                        .iter()
                        .filter_map(|a| a.as_any().downcast_ref::<Int64Array>())
                        .flat_map(|a| a.iter())
                        .collect(),
                ),
                (DataType::UInt64, _) => ColumnData::U64(
                    arrays
                        .iter()
                        .filter_map(|a| a.as_any().downcast_ref::<UInt64Array>())
                        .flat_map(|a| a.iter().map(|v| v.unwrap_or(0)))
                        .collect(),
                ),
                (DataType::Utf8, nullable) => {
                    let values: Vec<Option<String>> = arrays
                        .iter()
                        .filter_map(|a| a.as_any().downcast_ref::<StringArray>())
                        .flat_map(|a| a.iter().map(|v| v.map(str::to_owned)))
                        .collect();
                    if nullable {
                        ColumnData::OptStr(values)
                    } else {
                        ColumnData::Str(values.into_iter().map(Option::unwrap_or_default).collect())
                    }
                }
                (DataType::Boolean, nullable) => {
                    let values: Vec<Option<bool>> = arrays
                        .iter()
                        .filter_map(|a| a.as_any().downcast_ref::<BooleanArray>())
                        .flat_map(|a| a.iter())
                        .collect();
                    if nullable {
                        ColumnData::OptBool(values)
                    } else {
                        ColumnData::Bool(values.into_iter().map(|v| v.unwrap_or(false)).collect())
                    }
                }
                _ => return Err(unsupported()),
            };
            if data.len() != batches.iter().map(|b| b.num_rows()).sum::<usize>() {
                return Err(unsupported());
            }
            table.columns.push(Column {
                name: field.name().clone(),
                unit,
                description,
                data,
            });
        }
        Ok(table)
    }
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

/// The table as CSV: a header row, a units row (`#unit,...`), then the rows; floats in their
/// shortest round-trip form, nulls empty.
pub fn to_csv(table: &Table) -> String {
    let mut out = String::new();
    let names: Vec<String> = table.columns.iter().map(|c| csv_field(&c.name)).collect();
    out.push_str(&names.join(","));
    out.push('\n');
    let units: Vec<String> = table.columns.iter().map(|c| csv_field(&c.unit)).collect();
    out.push_str("#unit,");
    out.push_str(&units[1.min(units.len())..].join(","));
    out.push('\n');
    for i in 0..table.num_rows() {
        let cells: Vec<String> = table
            .columns
            .iter()
            .map(|c| match &c.data {
                ColumnData::F64(v) => v[i].to_string(),
                ColumnData::OptF64(v) => v[i].map(|x| x.to_string()).unwrap_or_default(),
                ColumnData::OptI64(v) => v[i].map(|x| x.to_string()).unwrap_or_default(),
                ColumnData::U64(v) => v[i].to_string(),
                ColumnData::Str(v) => csv_field(&v[i]),
                ColumnData::OptStr(v) => v[i].as_deref().map(csv_field).unwrap_or_default(),
                ColumnData::Bool(v) => v[i].to_string(),
                ColumnData::OptBool(v) => v[i].map(|x| x.to_string()).unwrap_or_default(),
            })
            .collect();
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}
