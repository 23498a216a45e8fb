//! A table as Arrow record batches (arrow-rs), handed out through the Arrow
//! C data and C stream interfaces (arrow-rs's `ffi`), which the PyCapsule
//! protocol carries to pyarrow, polars, duckdb or any other reader.

use arrow_array::ffi::{FFI_ArrowArray, FFI_ArrowSchema, to_ffi};
use arrow_array::ffi_stream::FFI_ArrowArrayStream;
use arrow_array::{
    ArrayRef, BooleanArray, Float64Array, Int64Array, RecordBatch, RecordBatchIterator,
    StringArray, StructArray,
};
use arrow_schema::{ArrowError, DataType, Field, Schema};
use std::ffi::CStr;
use std::sync::Arc;

/// A column's values.
#[derive(Clone)]
pub enum Values {
    Float(Vec<f64>),
    Int(Vec<i64>),
    /// a flag per row, `None` where missing (the CSV's empty cell)
    Bool(Vec<Option<bool>>),
    Text(Vec<Option<String>>),
}

/// One record batch's columns, by name.
pub type Columns = Vec<(String, Values)>;

fn array(v: Values) -> ArrayRef {
    match v {
        Values::Float(x) => Arc::new(Float64Array::from(x)),
        Values::Int(x) => Arc::new(Int64Array::from(x)),
        Values::Bool(x) => Arc::new(BooleanArray::from(x)),
        Values::Text(x) => Arc::new(StringArray::from(x)),
    }
}

fn data_type(v: &Values) -> DataType {
    match v {
        Values::Float(_) => DataType::Float64,
        Values::Int(_) => DataType::Int64,
        Values::Bool(_) => DataType::Boolean,
        Values::Text(_) => DataType::Utf8,
    }
}

/// The columns as one record batch (every field nullable, as the CSV's
/// cells may be empty).
pub fn batch(columns: Columns) -> Result<RecordBatch, ArrowError> {
    let fields: Vec<Field> = columns
        .iter()
        .map(|(n, v)| Field::new(n, data_type(v), true))
        .collect();
    let arrays = columns.into_iter().map(|(_, v)| array(v)).collect();
    RecordBatch::try_new(Arc::new(Schema::new(fields)), arrays)
}

/// The batch's schema, for `__arrow_c_schema__`.
pub fn schema(b: &RecordBatch) -> Result<FFI_ArrowSchema, ArrowError> {
    FFI_ArrowSchema::try_from(b.schema().as_ref())
}

/// The batch as one struct array, for `__arrow_c_array__`.
pub fn struct_array(b: RecordBatch) -> Result<(FFI_ArrowArray, FFI_ArrowSchema), ArrowError> {
    to_ffi(&StructArray::from(b).into())
}

/// A stream of the one batch, for `__arrow_c_stream__`.
pub fn stream(b: RecordBatch) -> FFI_ArrowArrayStream {
    let schema = b.schema();
    FFI_ArrowArrayStream::new(Box::new(RecordBatchIterator::new([Ok(b)], schema)))
}

/// The capsules' names the protocol fixes.
pub const SCHEMA: &CStr = c"arrow_schema";
pub const ARRAY: &CStr = c"arrow_array";
pub const STREAM: &CStr = c"arrow_array_stream";
