//! The fast path of a float series: [`FloatProbe`] serialises an item to its f64, in a register,
//! or refuses it, so [`super::Seq`] boxes an item as a full [`super::Item`] only when it is not a
//! float (a default run's 17 series of 1001 samples are ~17 000 such items).

use serde::ser::{self, Serialize};

/// A finite f64 or nothing: [`FloatProbe`]'s answer for anything else.
#[derive(Debug)]
pub struct NotFloat;

impl std::fmt::Display for NotFloat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("not a float")
    }
}

impl std::error::Error for NotFloat {}

impl ser::Error for NotFloat {
    fn custom<T: std::fmt::Display>(_msg: T) -> Self {
        NotFloat
    }
}

/// Serialises a finite float to itself and everything else to [`NotFloat`].
pub struct FloatProbe;

impl ser::Serializer for FloatProbe {
    type Ok = f64;
    type Error = NotFloat;
    type SerializeSeq = ser::Impossible<f64, NotFloat>;
    type SerializeTuple = ser::Impossible<f64, NotFloat>;
    type SerializeTupleStruct = ser::Impossible<f64, NotFloat>;
    type SerializeTupleVariant = ser::Impossible<f64, NotFloat>;
    type SerializeMap = ser::Impossible<f64, NotFloat>;
    type SerializeStruct = ser::Impossible<f64, NotFloat>;
    type SerializeStructVariant = ser::Impossible<f64, NotFloat>;

    fn serialize_f64(self, v: f64) -> std::result::Result<f64, NotFloat> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(NotFloat)
        }
    }
    fn serialize_f32(self, v: f32) -> std::result::Result<f64, NotFloat> {
        self.serialize_f64(v.into())
    }
    fn serialize_some<T: Serialize + ?Sized>(
        self,
        value: &T,
    ) -> std::result::Result<f64, NotFloat> {
        value.serialize(self)
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _name: &'static str,
        value: &T,
    ) -> std::result::Result<f64, NotFloat> {
        value.serialize(self)
    }
    fn serialize_bool(self, _v: bool) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_i8(self, _v: i8) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_i16(self, _v: i16) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_i32(self, _v: i32) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_i64(self, _v: i64) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_u8(self, _v: u8) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_u16(self, _v: u16) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_u32(self, _v: u32) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_u64(self, _v: u64) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_char(self, _v: char) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_str(self, _v: &str) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_bytes(self, _v: &[u8]) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_none(self) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_unit(self) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_unit_struct(self, _name: &'static str) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_unit_variant(
        self,
        _name: &'static str,
        _index: u32,
        _variant: &'static str,
    ) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _name: &'static str,
        _index: u32,
        _variant: &'static str,
        _value: &T,
    ) -> std::result::Result<f64, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_seq(
        self,
        _len: Option<usize>,
    ) -> std::result::Result<Self::SerializeSeq, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_tuple(self, _len: usize) -> std::result::Result<Self::SerializeTuple, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_tuple_struct(
        self,
        _name: &'static str,
        _len: usize,
    ) -> std::result::Result<Self::SerializeTupleStruct, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_tuple_variant(
        self,
        _name: &'static str,
        _index: u32,
        _variant: &'static str,
        _len: usize,
    ) -> std::result::Result<Self::SerializeTupleVariant, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_map(
        self,
        _len: Option<usize>,
    ) -> std::result::Result<Self::SerializeMap, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_struct(
        self,
        _name: &'static str,
        _len: usize,
    ) -> std::result::Result<Self::SerializeStruct, NotFloat> {
        Err(NotFloat)
    }
    fn serialize_struct_variant(
        self,
        _name: &'static str,
        _index: u32,
        _variant: &'static str,
        _len: usize,
    ) -> std::result::Result<Self::SerializeStructVariant, NotFloat> {
        Err(NotFloat)
    }
}
