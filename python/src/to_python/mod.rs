//! The core's answers → Python objects, through the same `Serialize` impls that write the CLI's
//! JSON, so the objects hold what `json.loads` of the CLI's output would hold, with its numeric
//! arrays as NumPy arrays:
//!
//! - an array whose items are all floats → a 1-D `float64` array; all integers (fitting i64) →
//!   a 1-D `int64` array;
//! - an array of such arrays, all floats or all integers and all of one length → a 2-D array,
//!   one row each (`q` is (2, n): `q[0]` is joint 1's series);
//! - every other array (empty, of objects, with nulls, mixed) → a list, its numeric items as
//!   arrays; a struct or map → a dict in the JSON's key order; None, bool, int, float and str
//!   as in the JSON, with a non-finite float as None (serde_json writes it as `null`).
//!
//! Floats cross unchanged (the f64 the core computed), so the arrays are the CLI's numbers bit
//! for bit. Serialising straight into these buffers, rather than through a `serde_json::Value`,
//! keeps the conversion of a default run's 17 series of 1001 samples to a small fraction of
//! the run (docs/notebooks.md, "Speed").

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use pyo3::BoundObject;
use serde::ser::{self, Serialize};

mod float_probe;
mod key;

use float_probe::FloatProbe;
use key::KeySerializer;

/// `value` as Python objects (see the module doc).
///
/// # Errors
/// What allocating the objects raises, or a `RuntimeError` for a map key JSON cannot hold.
pub fn object<'py, T: Serialize + ?Sized>(
    py: Python<'py>,
    value: &T,
) -> PyResult<Bound<'py, PyAny>> {
    value
        .serialize(ItemSerializer { py })
        .map_err(|e| e.0)?
        .into_py(py)
}

/// A serialised value, its numbers kept unboxed until the enclosing array knows its kind.
enum Item<'py> {
    Float(f64),
    Int(i64),
    Numbers(Numbers),
    Object(Bound<'py, PyAny>),
}

/// A finished array of one numeric kind, not yet a NumPy array (it may become a matrix row).
enum Numbers {
    Floats(Vec<f64>),
    Ints(Vec<i64>),
}

impl<'py> Item<'py> {
    fn into_py(self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(match self {
            Item::Float(x) => x.into_pyobject(py)?.into_any(),
            Item::Int(i) => i.into_pyobject(py)?.into_any(),
            Item::Numbers(Numbers::Floats(x)) => PyArray1::from_vec(py, x).into_any(),
            Item::Numbers(Numbers::Ints(x)) => PyArray1::from_vec(py, x).into_any(),
            Item::Object(o) => o,
        })
    }
}

/// The error of a serialisation into Python: the Python exception to raise.
#[derive(Debug)]
pub struct Error(PyErr);

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

impl std::error::Error for Error {}

impl ser::Error for Error {
    fn custom<T: std::fmt::Display>(msg: T) -> Self {
        Error(PyRuntimeError::new_err(msg.to_string()))
    }
}

impl From<PyErr> for Error {
    fn from(e: PyErr) -> Self {
        Error(e)
    }
}

type Result<T> = std::result::Result<T, Error>;

#[derive(Clone, Copy)]
struct ItemSerializer<'py> {
    py: Python<'py>,
}

impl<'py> ItemSerializer<'py> {
    fn object<T: IntoPyObject<'py>>(self, value: T) -> Result<Item<'py>> {
        let obj = value.into_pyobject(self.py).map_err(Into::into)?;
        Ok(Item::Object(obj.into_bound().into_any()))
    }

    /// `{variant: value}`, serde_json's form of a non-unit enum variant.
    fn tagged(self, variant: &str, value: Item<'py>) -> Result<Item<'py>> {
        let dict = PyDict::new(self.py);
        dict.set_item(variant, value.into_py(self.py)?)?;
        Ok(Item::Object(dict.into_any()))
    }
}

impl<'py> ser::Serializer for ItemSerializer<'py> {
    type Ok = Item<'py>;
    type Error = Error;
    type SerializeSeq = Seq<'py>;
    type SerializeTuple = Seq<'py>;
    type SerializeTupleStruct = Seq<'py>;
    type SerializeTupleVariant = Tagged<Seq<'py>>;
    type SerializeMap = Map<'py>;
    type SerializeStruct = Map<'py>;
    type SerializeStructVariant = Tagged<Map<'py>>;

    fn serialize_bool(self, v: bool) -> Result<Item<'py>> {
        self.object(v)
    }
    fn serialize_i8(self, v: i8) -> Result<Item<'py>> {
        Ok(Item::Int(v.into()))
    }
    fn serialize_i16(self, v: i16) -> Result<Item<'py>> {
        Ok(Item::Int(v.into()))
    }
    fn serialize_i32(self, v: i32) -> Result<Item<'py>> {
        Ok(Item::Int(v.into()))
    }
    fn serialize_i64(self, v: i64) -> Result<Item<'py>> {
        Ok(Item::Int(v))
    }
    fn serialize_i128(self, v: i128) -> Result<Item<'py>> {
        match i64::try_from(v) {
            Ok(i) => Ok(Item::Int(i)),
            Err(_) => self.object(v),
        }
    }
    fn serialize_u8(self, v: u8) -> Result<Item<'py>> {
        Ok(Item::Int(v.into()))
    }
    fn serialize_u16(self, v: u16) -> Result<Item<'py>> {
        Ok(Item::Int(v.into()))
    }
    fn serialize_u32(self, v: u32) -> Result<Item<'py>> {
        Ok(Item::Int(v.into()))
    }
    fn serialize_u64(self, v: u64) -> Result<Item<'py>> {
        match i64::try_from(v) {
            Ok(i) => Ok(Item::Int(i)),
            Err(_) => self.object(v),
        }
    }
    fn serialize_u128(self, v: u128) -> Result<Item<'py>> {
        match i64::try_from(v) {
            Ok(i) => Ok(Item::Int(i)),
            Err(_) => self.object(v),
        }
    }
    fn serialize_f32(self, v: f32) -> Result<Item<'py>> {
        self.serialize_f64(v.into())
    }
    fn serialize_f64(self, v: f64) -> Result<Item<'py>> {
        if v.is_finite() {
            Ok(Item::Float(v))
        } else {
            self.serialize_unit()
        }
    }
    fn serialize_char(self, v: char) -> Result<Item<'py>> {
        self.object(v.to_string())
    }
    fn serialize_str(self, v: &str) -> Result<Item<'py>> {
        self.object(v)
    }
    fn serialize_bytes(self, v: &[u8]) -> Result<Item<'py>> {
        Ok(Item::Numbers(Numbers::Ints(
            v.iter().map(|&b| i64::from(b)).collect(),
        )))
    }
    fn serialize_none(self) -> Result<Item<'py>> {
        self.serialize_unit()
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<Item<'py>> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<Item<'py>> {
        Ok(Item::Object(self.py.None().into_bound(self.py)))
    }
    fn serialize_unit_struct(self, _name: &'static str) -> Result<Item<'py>> {
        self.serialize_unit()
    }
    fn serialize_unit_variant(
        self,
        _name: &'static str,
        _index: u32,
        variant: &'static str,
    ) -> Result<Item<'py>> {
        self.object(variant)
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _name: &'static str,
        value: &T,
    ) -> Result<Item<'py>> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _name: &'static str,
        _index: u32,
        variant: &'static str,
        value: &T,
    ) -> Result<Item<'py>> {
        let inner = value.serialize(self)?;
        self.tagged(variant, inner)
    }
    fn serialize_seq(self, len: Option<usize>) -> Result<Seq<'py>> {
        Ok(Seq::new(self.py, len.unwrap_or(0)))
    }
    fn serialize_tuple(self, len: usize) -> Result<Seq<'py>> {
        Ok(Seq::new(self.py, len))
    }
    fn serialize_tuple_struct(self, _name: &'static str, len: usize) -> Result<Seq<'py>> {
        Ok(Seq::new(self.py, len))
    }
    fn serialize_tuple_variant(
        self,
        _name: &'static str,
        _index: u32,
        variant: &'static str,
        len: usize,
    ) -> Result<Tagged<Seq<'py>>> {
        Ok(Tagged {
            variant,
            inner: Seq::new(self.py, len),
        })
    }
    fn serialize_map(self, _len: Option<usize>) -> Result<Map<'py>> {
        Ok(Map::new(self.py))
    }
    fn serialize_struct(self, _name: &'static str, _len: usize) -> Result<Map<'py>> {
        Ok(Map::new(self.py))
    }
    fn serialize_struct_variant(
        self,
        _name: &'static str,
        _index: u32,
        variant: &'static str,
        _len: usize,
    ) -> Result<Tagged<Map<'py>>> {
        Ok(Tagged {
            variant,
            inner: Map::new(self.py),
        })
    }
}

/// An array being serialised: numbers stay in a typed buffer while they are all of one kind.
struct Seq<'py> {
    py: Python<'py>,
    items: Items<'py>,
}

enum Items<'py> {
    Empty(usize),
    Floats(Vec<f64>),
    Ints(Vec<i64>),
    Rows(Vec<Numbers>),
    Mixed(Vec<Item<'py>>),
}

impl<'py> Seq<'py> {
    fn new(py: Python<'py>, capacity: usize) -> Self {
        Seq {
            py,
            items: Items::Empty(capacity),
        }
    }

    fn push(&mut self, item: Item<'py>) {
        // The common case, an item of the kind so far, appends in place.
        match (&mut self.items, item) {
            (Items::Floats(v), Item::Float(x)) => v.push(x),
            (Items::Ints(v), Item::Int(i)) => v.push(i),
            (Items::Rows(v), Item::Numbers(row)) => v.push(row),
            (Items::Mixed(v), item) => v.push(item),
            (items, item) => {
                *items = match std::mem::replace(items, Items::Empty(0)) {
                    Items::Empty(n) => match item {
                        Item::Float(x) => Items::Floats(with_first(n, x)),
                        Item::Int(i) => Items::Ints(with_first(n, i)),
                        Item::Numbers(row) => Items::Rows(with_first(n, row)),
                        item => Items::Mixed(with_first(n, item)),
                    },
                    other => {
                        let mut v = other.into_items();
                        v.push(item);
                        Items::Mixed(v)
                    }
                }
            }
        }
    }

    fn finish(self) -> Result<Item<'py>> {
        let py = self.py;
        Ok(match self.items {
            Items::Empty(_) => Item::Object(PyList::empty(py).into_any()),
            Items::Floats(v) => Item::Numbers(Numbers::Floats(v)),
            Items::Ints(v) => Item::Numbers(Numbers::Ints(v)),
            Items::Rows(rows) => match matrix(py, &rows)? {
                Some(m) => Item::Object(m),
                None => Item::Object(list(py, rows.into_iter().map(Item::Numbers))?),
            },
            Items::Mixed(v) => Item::Object(list(py, v)?),
        })
    }
}

impl<'py> Items<'py> {
    /// The items so far, boxed one by one, for an array that turned out mixed.
    fn into_items(self) -> Vec<Item<'py>> {
        match self {
            Items::Empty(_) => Vec::new(),
            Items::Floats(v) => v.into_iter().map(Item::Float).collect(),
            Items::Ints(v) => v.into_iter().map(Item::Int).collect(),
            Items::Rows(v) => v.into_iter().map(Item::Numbers).collect(),
            Items::Mixed(v) => v,
        }
    }
}

fn with_first<T>(capacity: usize, first: T) -> Vec<T> {
    let mut v = Vec::with_capacity(capacity.max(1));
    v.push(first);
    v
}

fn list<'py>(
    py: Python<'py>,
    items: impl IntoIterator<Item = Item<'py>>,
) -> PyResult<Bound<'py, PyAny>> {
    let list = PyList::empty(py);
    for item in items {
        list.append(item.into_py(py)?)?;
    }
    Ok(list.into_any())
}

/// The rows as one 2-D array when they are all floats or all integers, of one length.
fn matrix<'py>(py: Python<'py>, rows: &[Numbers]) -> PyResult<Option<Bound<'py, PyAny>>> {
    fn stack<'a, T: numpy::Element + Copy + 'a>(
        py: Python<'_>,
        rows: impl ExactSizeIterator<Item = Option<&'a Vec<T>>>,
    ) -> PyResult<Option<Bound<'_, PyAny>>> {
        let count = rows.len();
        let mut values = Vec::new();
        let mut columns = None;
        for row in rows {
            let Some(row) = row.filter(|r| columns.is_none_or(|n| r.len() == n)) else {
                return Ok(None);
            };
            columns = Some(row.len());
            values.extend_from_slice(row);
        }
        let shape = (count, columns.unwrap_or(0));
        let a = Array2::from_shape_vec(shape, values)
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        Ok(Some(a.into_pyarray(py).into_any()))
    }
    match rows.first() {
        Some(Numbers::Floats(_)) => stack(
            py,
            rows.iter().map(|r| match r {
                Numbers::Floats(v) => Some(v),
                Numbers::Ints(_) => None,
            }),
        ),
        Some(Numbers::Ints(_)) => stack(
            py,
            rows.iter().map(|r| match r {
                Numbers::Ints(v) => Some(v),
                Numbers::Floats(_) => None,
            }),
        ),
        None => Ok(None),
    }
}

impl<'py> ser::SerializeSeq for Seq<'py> {
    type Ok = Item<'py>;
    type Error = Error;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<()> {
        // The hot loop of a series: while the array holds floats, each item is tried as a float
        // alone (an f64 returned in a register) and serialised in full only if it is not one.
        if let Items::Floats(v) = &mut self.items {
            if let Ok(x) = value.serialize(FloatProbe) {
                v.push(x);
                return Ok(());
            }
        }
        let item = value.serialize(ItemSerializer { py: self.py })?;
        self.push(item);
        Ok(())
    }
    fn end(self) -> Result<Item<'py>> {
        self.finish()
    }
}

impl<'py> ser::SerializeTuple for Seq<'py> {
    type Ok = Item<'py>;
    type Error = Error;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<()> {
        ser::SerializeSeq::serialize_element(self, value)
    }
    fn end(self) -> Result<Item<'py>> {
        self.finish()
    }
}

impl<'py> ser::SerializeTupleStruct for Seq<'py> {
    type Ok = Item<'py>;
    type Error = Error;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<()> {
        ser::SerializeSeq::serialize_element(self, value)
    }
    fn end(self) -> Result<Item<'py>> {
        self.finish()
    }
}

/// An object being serialised, as a dict in serialisation order (the JSON's key order).
struct Map<'py> {
    py: Python<'py>,
    dict: Bound<'py, PyDict>,
    key: Option<String>,
}

impl<'py> Map<'py> {
    fn new(py: Python<'py>) -> Self {
        Map {
            py,
            dict: PyDict::new(py),
            key: None,
        }
    }

    fn set<T: Serialize + ?Sized>(&mut self, key: &str, value: &T) -> Result<()> {
        let item = value.serialize(ItemSerializer { py: self.py })?;
        self.dict.set_item(key, item.into_py(self.py)?)?;
        Ok(())
    }
}

impl<'py> ser::SerializeMap for Map<'py> {
    type Ok = Item<'py>;
    type Error = Error;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<()> {
        self.key = Some(key.serialize(KeySerializer)?);
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<()> {
        let key = self
            .key
            .take()
            .ok_or_else(|| <Error as ser::Error>::custom("a map value without its key"))?;
        self.set(&key, value)
    }
    fn end(self) -> Result<Item<'py>> {
        Ok(Item::Object(self.dict.into_any()))
    }
}

impl<'py> ser::SerializeStruct for Map<'py> {
    type Ok = Item<'py>;
    type Error = Error;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<()> {
        self.set(key, value)
    }
    fn end(self) -> Result<Item<'py>> {
        Ok(Item::Object(self.dict.into_any()))
    }
}

/// A tuple or struct variant: `{variant: [...]}` or `{variant: {...}}`.
struct Tagged<S> {
    variant: &'static str,
    inner: S,
}

impl<'py> ser::SerializeTupleVariant for Tagged<Seq<'py>> {
    type Ok = Item<'py>;
    type Error = Error;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<()> {
        ser::SerializeSeq::serialize_element(&mut self.inner, value)
    }
    fn end(self) -> Result<Item<'py>> {
        let py = self.inner.py;
        let inner = self.inner.finish()?;
        ItemSerializer { py }.tagged(self.variant, inner)
    }
}

impl<'py> ser::SerializeStructVariant for Tagged<Map<'py>> {
    type Ok = Item<'py>;
    type Error = Error;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<()> {
        self.inner.set(key, value)
    }
    fn end(self) -> Result<Item<'py>> {
        let py = self.inner.py;
        let inner = Item::Object(self.inner.dict.into_any());
        ItemSerializer { py }.tagged(self.variant, inner)
    }
}
