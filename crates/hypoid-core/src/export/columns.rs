//! Rows as columns: the same `Serialize` rows the CSV writer takes, each
//! field gathered into a typed column under its CSV name. Python's arrays
//! are these columns, so they are the CSV's columns by construction, with
//! the f64 values the CSV's shortest round-trip decimals stand for.

use serde::Serialize;
use serde::ser::{self, Impossible, SerializeStruct, Serializer};
use std::fmt;

/// One column of values.
#[derive(Clone, Debug, PartialEq)]
pub enum Column {
    /// Floats, and integers that may be missing: NaN where missing.
    Float(Vec<f64>),
    /// Integers present in every row.
    Int(Vec<i64>),
    Bool(Vec<Option<bool>>),
    /// Names (direction, status, kind …): `None` where missing.
    Text(Vec<Option<String>>),
}

impl Column {
    pub fn len(&self) -> usize {
        match self {
            Column::Float(v) => v.len(),
            Column::Int(v) => v.len(),
            Column::Bool(v) => v.len(),
            Column::Text(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Named columns in the CSV's order.
pub type Columns = Vec<(String, Column)>;

/// Why rows did not make columns: a field of a type no column holds, or
/// rows of different fields (a bug in the writer, not the user's input).
#[derive(Debug)]
pub struct ColumnError(String);

impl fmt::Display for ColumnError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ColumnError {}

impl ser::Error for ColumnError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        ColumnError(msg.to_string())
    }
}

/// One field's value.
#[derive(Clone, Debug, PartialEq)]
enum Value {
    Float(f64),
    Int(i64),
    Bool(bool),
    Text(String),
    Missing,
}

/// The rows as columns. Every row must serialize as a struct of the same
/// fields; a column is `Int` where every row has a plain (not optional)
/// integer.
pub fn columns<T: Serialize>(rows: impl IntoIterator<Item = T>) -> Result<Columns, ColumnError> {
    let mut names: Vec<&'static str> = Vec::new();
    let mut values: Vec<Vec<Value>> = Vec::new();
    for (i, row) in rows.into_iter().enumerate() {
        let fields = row.serialize(RowSer::default())?;
        if i == 0 {
            names = fields.iter().map(|f| f.0).collect();
            values = vec![Vec::new(); names.len()];
        } else if fields.len() != names.len() || fields.iter().zip(&names).any(|(f, n)| f.0 != *n) {
            return Err(ColumnError(format!("row {i} has other fields than row 0")));
        }
        for (col, (_, v)) in values.iter_mut().zip(fields) {
            col.push(v);
        }
    }
    Ok(names
        .into_iter()
        .zip(values)
        .map(|(n, vs)| (n.to_string(), typed(vs)))
        .collect())
}

/// The columns of no rows, named and typed as one placeholder row's: what a
/// CSV of no rows says with its header alone.
pub fn header<T: Serialize>(placeholder: T) -> Result<Columns, ColumnError> {
    let mut cols = columns([placeholder])?;
    for (_, c) in &mut cols {
        match c {
            Column::Float(v) => v.clear(),
            Column::Int(v) => v.clear(),
            Column::Bool(v) => v.clear(),
            Column::Text(v) => v.clear(),
        }
    }
    Ok(cols)
}

/// The narrowest column that holds every value.
fn typed(vs: Vec<Value>) -> Column {
    let all = |f: fn(&Value) -> bool| vs.iter().all(f);
    if all(|v| matches!(v, Value::Int(_))) {
        return Column::Int(
            vs.iter()
                .map(|v| if let Value::Int(i) = v { *i } else { 0 })
                .collect(),
        );
    }
    if all(|v| matches!(v, Value::Int(_) | Value::Float(_) | Value::Missing))
        && !all(|v| *v == Value::Missing)
    {
        return Column::Float(
            vs.iter()
                .map(|v| match v {
                    Value::Int(i) => *i as f64,
                    Value::Float(x) => *x,
                    _ => f64::NAN,
                })
                .collect(),
        );
    }
    if all(|v| matches!(v, Value::Bool(_) | Value::Missing)) && !all(|v| *v == Value::Missing) {
        return Column::Bool(
            vs.iter()
                .map(|v| {
                    if let Value::Bool(b) = v {
                        Some(*b)
                    } else {
                        None
                    }
                })
                .collect(),
        );
    }
    Column::Text(
        vs.into_iter()
            .map(|v| match v {
                Value::Text(s) => Some(s),
                Value::Missing => None,
                Value::Float(x) => Some(x.to_string()),
                Value::Int(i) => Some(i.to_string()),
                Value::Bool(b) => Some(b.to_string()),
            })
            .collect(),
    )
}

/// Serializes one row: a struct, field by field.
#[derive(Default)]
struct RowSer {
    fields: Vec<(&'static str, Value)>,
}

impl SerializeStruct for RowSer {
    type Ok = Vec<(&'static str, Value)>;
    type Error = ColumnError;

    fn serialize_field<T: ?Sized + Serialize>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), ColumnError> {
        self.fields.push((key, value.serialize(ValueSer)?));
        Ok(())
    }

    fn end(self) -> Result<Self::Ok, ColumnError> {
        Ok(self.fields)
    }
}

/// Refuses what is not a struct row or a plain field.
fn unsupported<T>(what: &str) -> Result<T, ColumnError> {
    Err(ColumnError(format!("a {what} is not a column's value")))
}

macro_rules! refuse_compounds {
    ($ok:ty) => {
        type SerializeSeq = Impossible<$ok, ColumnError>;
        type SerializeTuple = Impossible<$ok, ColumnError>;
        type SerializeTupleStruct = Impossible<$ok, ColumnError>;
        type SerializeTupleVariant = Impossible<$ok, ColumnError>;
        type SerializeMap = Impossible<$ok, ColumnError>;
        type SerializeStructVariant = Impossible<$ok, ColumnError>;
        fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, ColumnError> {
            unsupported("sequence")
        }
        fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, ColumnError> {
            unsupported("tuple")
        }
        fn serialize_tuple_struct(
            self,
            _: &'static str,
            _: usize,
        ) -> Result<Self::SerializeTupleStruct, ColumnError> {
            unsupported("tuple struct")
        }
        fn serialize_tuple_variant(
            self,
            _: &'static str,
            _: u32,
            _: &'static str,
            _: usize,
        ) -> Result<Self::SerializeTupleVariant, ColumnError> {
            unsupported("tuple variant")
        }
        fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, ColumnError> {
            unsupported("map")
        }
        fn serialize_struct_variant(
            self,
            _: &'static str,
            _: u32,
            _: &'static str,
            _: usize,
        ) -> Result<Self::SerializeStructVariant, ColumnError> {
            unsupported("struct variant")
        }
        fn serialize_bytes(self, _: &[u8]) -> Result<$ok, ColumnError> {
            unsupported("byte string")
        }
        fn serialize_newtype_variant<T: ?Sized + Serialize>(
            self,
            _: &'static str,
            _: u32,
            _: &'static str,
            _: &T,
        ) -> Result<$ok, ColumnError> {
            unsupported("newtype variant")
        }
    };
}

impl Serializer for RowSer {
    type Ok = Vec<(&'static str, Value)>;
    type Error = ColumnError;
    type SerializeStruct = RowSer;
    refuse_compounds!(Self::Ok);

    fn serialize_struct(self, _: &'static str, n: usize) -> Result<RowSer, ColumnError> {
        Ok(RowSer {
            fields: Vec::with_capacity(n),
        })
    }
    fn serialize_bool(self, _: bool) -> Result<Self::Ok, ColumnError> {
        unsupported("row of one value")
    }
    fn serialize_i64(self, _: i64) -> Result<Self::Ok, ColumnError> {
        unsupported("row of one value")
    }
    fn serialize_u64(self, _: u64) -> Result<Self::Ok, ColumnError> {
        unsupported("row of one value")
    }
    fn serialize_f64(self, _: f64) -> Result<Self::Ok, ColumnError> {
        unsupported("row of one value")
    }
    fn serialize_char(self, _: char) -> Result<Self::Ok, ColumnError> {
        unsupported("row of one value")
    }
    fn serialize_str(self, _: &str) -> Result<Self::Ok, ColumnError> {
        unsupported("row of one value")
    }
    fn serialize_none(self) -> Result<Self::Ok, ColumnError> {
        unsupported("row of one value")
    }
    fn serialize_some<T: ?Sized + Serialize>(self, v: &T) -> Result<Self::Ok, ColumnError> {
        v.serialize(self)
    }
    fn serialize_unit(self) -> Result<Self::Ok, ColumnError> {
        unsupported("row of one value")
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<Self::Ok, ColumnError> {
        unsupported("row of one value")
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
    ) -> Result<Self::Ok, ColumnError> {
        unsupported("row of one value")
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        v: &T,
    ) -> Result<Self::Ok, ColumnError> {
        v.serialize(self)
    }
    // (the narrower integers and floats default through these)
    fn serialize_i8(self, v: i8) -> Result<Self::Ok, ColumnError> {
        self.serialize_i64(v.into())
    }
    fn serialize_i16(self, v: i16) -> Result<Self::Ok, ColumnError> {
        self.serialize_i64(v.into())
    }
    fn serialize_i32(self, v: i32) -> Result<Self::Ok, ColumnError> {
        self.serialize_i64(v.into())
    }
    fn serialize_u8(self, v: u8) -> Result<Self::Ok, ColumnError> {
        self.serialize_u64(v.into())
    }
    fn serialize_u16(self, v: u16) -> Result<Self::Ok, ColumnError> {
        self.serialize_u64(v.into())
    }
    fn serialize_u32(self, v: u32) -> Result<Self::Ok, ColumnError> {
        self.serialize_u64(v.into())
    }
    fn serialize_f32(self, v: f32) -> Result<Self::Ok, ColumnError> {
        self.serialize_f64(v.into())
    }
}

/// Serializes one field's value.
struct ValueSer;

impl Serializer for ValueSer {
    type Ok = Value;
    type Error = ColumnError;
    type SerializeStruct = Impossible<Value, ColumnError>;
    refuse_compounds!(Value);

    fn serialize_struct(
        self,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStruct, ColumnError> {
        unsupported("struct")
    }
    fn serialize_bool(self, v: bool) -> Result<Value, ColumnError> {
        Ok(Value::Bool(v))
    }
    fn serialize_i64(self, v: i64) -> Result<Value, ColumnError> {
        Ok(Value::Int(v))
    }
    fn serialize_u64(self, v: u64) -> Result<Value, ColumnError> {
        Ok(i64::try_from(v).map_or(Value::Float(v as f64), Value::Int))
    }
    fn serialize_f64(self, v: f64) -> Result<Value, ColumnError> {
        Ok(Value::Float(v))
    }
    fn serialize_char(self, v: char) -> Result<Value, ColumnError> {
        Ok(Value::Text(v.to_string()))
    }
    fn serialize_str(self, v: &str) -> Result<Value, ColumnError> {
        Ok(Value::Text(v.to_string()))
    }
    fn serialize_none(self) -> Result<Value, ColumnError> {
        Ok(Value::Missing)
    }
    /// An optional integer is a float column's (NaN where missing, as a
    /// CSV reader makes it), whether or not this run left one out.
    fn serialize_some<T: ?Sized + Serialize>(self, v: &T) -> Result<Value, ColumnError> {
        Ok(match v.serialize(self)? {
            Value::Int(i) => Value::Float(i as f64),
            other => other,
        })
    }
    fn serialize_unit(self) -> Result<Value, ColumnError> {
        Ok(Value::Missing)
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<Value, ColumnError> {
        Ok(Value::Missing)
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
    ) -> Result<Value, ColumnError> {
        Ok(Value::Text(variant.to_string()))
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        v: &T,
    ) -> Result<Value, ColumnError> {
        v.serialize(self)
    }
    fn serialize_i8(self, v: i8) -> Result<Value, ColumnError> {
        self.serialize_i64(v.into())
    }
    fn serialize_i16(self, v: i16) -> Result<Value, ColumnError> {
        self.serialize_i64(v.into())
    }
    fn serialize_i32(self, v: i32) -> Result<Value, ColumnError> {
        self.serialize_i64(v.into())
    }
    fn serialize_u8(self, v: u8) -> Result<Value, ColumnError> {
        self.serialize_u64(v.into())
    }
    fn serialize_u16(self, v: u16) -> Result<Value, ColumnError> {
        self.serialize_u64(v.into())
    }
    fn serialize_u32(self, v: u32) -> Result<Value, ColumnError> {
        self.serialize_u64(v.into())
    }
    fn serialize_f32(self, v: f32) -> Result<Value, ColumnError> {
        self.serialize_f64(v.into())
    }
}

#[cfg(test)]
#[path = "columns_tests.rs"]
mod tests;
