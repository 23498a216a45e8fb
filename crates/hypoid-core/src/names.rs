//! Every enum's text name comes from its serde derive, so preset files,
//! command-line flags, CSV cells and the screen cannot disagree: [`Named`]
//! reads the name serde writes and parses what serde reads.

use serde::de::DeserializeOwned;
use serde::de::IntoDeserializer;
use serde::de::value::{Error as DeError, StrDeserializer};
use serde::ser::{self, Impossible, Serialize, Serializer};
use std::fmt;

/// A unit-variant enum with a serde name per variant and a complete list of
/// variants (`strum::VariantArray`, so a new variant cannot be forgotten).
pub trait Named: Serialize + DeserializeOwned + Copy + strum::VariantArray + 'static {
    /// The name serde writes, e.g. `asymmetry_only`.
    fn name(self) -> &'static str {
        variant_name(&self).expect("Named is derived for unit variants only")
    }

    /// The variant serde reads from `s`.
    fn parse(s: &str) -> Option<Self> {
        let de: StrDeserializer<DeError> = s.into_deserializer();
        Self::deserialize(de).ok()
    }

    /// Every variant, in declaration order.
    fn all() -> &'static [Self] {
        Self::VARIANTS
    }

    /// "a, b or c": the names, for error messages.
    fn choices() -> String {
        let names: Vec<_> = Self::all().iter().map(|v| v.name()).collect();
        either(&names)
    }
}

/// "a, b or c".
pub fn either(names: &[&str]) -> String {
    match names.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
        _ => names.join(""),
    }
}

impl<T: Serialize + DeserializeOwned + Copy + strum::VariantArray + 'static> Named for T {}

/// The serialized name of a unit variant; `None` for anything else.
pub fn variant_name<T: Serialize + ?Sized>(v: &T) -> Option<&'static str> {
    v.serialize(VariantName).ok()
}

#[derive(Debug)]
struct NotAUnitVariant;

impl fmt::Display for NotAUnitVariant {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("not a unit variant")
    }
}

impl std::error::Error for NotAUnitVariant {}

impl ser::Error for NotAUnitVariant {
    fn custom<M: fmt::Display>(_: M) -> Self {
        NotAUnitVariant
    }
}

/// A serializer that only answers for unit variants, with their name.
struct VariantName;

macro_rules! refuse {
    ($($f:ident: $t:ty),*) => {
        $(fn $f(self, _: $t) -> Result<Self::Ok, Self::Error> { Err(NotAUnitVariant) })*
    };
}

impl Serializer for VariantName {
    type Ok = &'static str;
    type Error = NotAUnitVariant;
    type SerializeSeq = Impossible<&'static str, NotAUnitVariant>;
    type SerializeTuple = Impossible<&'static str, NotAUnitVariant>;
    type SerializeTupleStruct = Impossible<&'static str, NotAUnitVariant>;
    type SerializeTupleVariant = Impossible<&'static str, NotAUnitVariant>;
    type SerializeMap = Impossible<&'static str, NotAUnitVariant>;
    type SerializeStruct = Impossible<&'static str, NotAUnitVariant>;
    type SerializeStructVariant = Impossible<&'static str, NotAUnitVariant>;

    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
    ) -> Result<&'static str, NotAUnitVariant> {
        Ok(variant)
    }

    refuse!(serialize_bool: bool, serialize_i8: i8, serialize_i16: i16, serialize_i32: i32,
        serialize_i64: i64, serialize_u8: u8, serialize_u16: u16, serialize_u32: u32,
        serialize_u64: u64, serialize_f32: f32, serialize_f64: f64, serialize_char: char,
        serialize_str: &str, serialize_bytes: &[u8], serialize_unit_struct: &'static str);

    fn serialize_none(self) -> Result<&'static str, NotAUnitVariant> {
        Err(NotAUnitVariant)
    }
    fn serialize_some<T: Serialize + ?Sized>(self, _: &T) -> Result<&'static str, NotAUnitVariant> {
        Err(NotAUnitVariant)
    }
    fn serialize_unit(self) -> Result<&'static str, NotAUnitVariant> {
        Err(NotAUnitVariant)
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: &T,
    ) -> Result<&'static str, NotAUnitVariant> {
        Err(NotAUnitVariant)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<&'static str, NotAUnitVariant> {
        Err(NotAUnitVariant)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, NotAUnitVariant> {
        Err(NotAUnitVariant)
    }
    fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, NotAUnitVariant> {
        Err(NotAUnitVariant)
    }
    fn serialize_tuple_struct(
        self,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleStruct, NotAUnitVariant> {
        Err(NotAUnitVariant)
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, NotAUnitVariant> {
        Err(NotAUnitVariant)
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, NotAUnitVariant> {
        Err(NotAUnitVariant)
    }
    fn serialize_struct(
        self,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStruct, NotAUnitVariant> {
        Err(NotAUnitVariant)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, NotAUnitVariant> {
        Err(NotAUnitVariant)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(
        Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize, strum::VariantArray,
    )]
    #[serde(rename_all = "snake_case")]
    enum Shade {
        DarkRed,
        Blue,
    }

    #[test]
    fn names_round_trip_through_serde() {
        assert_eq!(Shade::DarkRed.name(), "dark_red");
        assert_eq!(Shade::parse("blue"), Some(Shade::Blue));
        assert_eq!(Shade::parse("Blue"), None);
        assert_eq!(Shade::choices(), "dark_red or blue");
        // the same text as a real serde format writes
        assert_eq!(
            serde_json::to_string(&Shade::DarkRed).unwrap(),
            "\"dark_red\""
        );
        assert_eq!(variant_name(&3.0), None);
    }
}
