//! Results into Python objects: the library's result, serialized as the CLI's JSON document
//! serializes it (`serde_json`'s data model: structs and maps as dicts, unit variants as
//! strings, other variants as `{variant: value}`, `None` and non-finite numbers as `None`),
//! straight into dicts, lists, numbers and strings, with every sequence of floats a numpy
//! `float64` array.
//!
//! Copies: a sequence of floats is gathered once into a vector whose buffer numpy takes over
//! (one copy of the result's numbers, none in Python).

use crate::errors;
use numpy::IntoPyArray;
use pyo3::IntoPyObjectExt;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde::Serialize;
use serde::ser::{self, Impossible};
use std::fmt::Display;

/// How sequences of floats come out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Arrays {
    /// As numpy `float64` arrays.
    Numpy,
    /// As Python lists (a vehicle's fields, read as a dict).
    Lists,
}

/// `value` as Python objects.
pub fn to_python<T: Serialize + ?Sized>(py: Python<'_>, value: &T, arrays: Arrays) -> PyResult<PyObject> {
    let out = value.serialize(ToPython { py, arrays }).map_err(|e| match e.0 {
        Some(err) => err,
        None => errors::failed(py, format!("cannot encode the result: {}", e.1)),
    })?;
    out.into_object(py)
}

/// A serialization error: a Python error, or a message.
#[derive(Debug)]
pub struct Error(Option<PyErr>, String);

impl Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.1)
    }
}

impl std::error::Error for Error {}

impl ser::Error for Error {
    fn custom<M: Display>(message: M) -> Self {
        Error(None, message.to_string())
    }
}

impl From<PyErr> for Error {
    fn from(e: PyErr) -> Self {
        let message = e.to_string();
        Error(Some(e), message)
    }
}

/// A serialized value: a float kept as a number (so that a sequence of them becomes one
/// array), anything else a Python object.
pub enum Out {
    /// A finite float.
    Float(f64),
    /// Any other value.
    Object(PyObject),
}

impl Out {
    fn into_object(self, py: Python<'_>) -> PyResult<PyObject> {
        match self {
            Out::Float(x) => x.into_py_any(py),
            Out::Object(o) => Ok(o),
        }
    }
}

#[derive(Clone, Copy)]
struct ToPython<'py> {
    py: Python<'py>,
    arrays: Arrays,
}

impl ToPython<'_> {
    fn object<T: for<'a> IntoPyObject<'a>>(self, value: T) -> Result<Out, Error> {
        Ok(Out::Object(value.into_py_any(self.py)?))
    }

    fn none(self) -> Result<Out, Error> {
        Ok(Out::Object(self.py.None()))
    }

    /// `{variant: value}`.
    fn tagged(self, variant: &str, value: Out) -> Result<Out, Error> {
        let dict = PyDict::new(self.py);
        dict.set_item(variant, value.into_object(self.py)?)?;
        Ok(Out::Object(dict.into_any().unbind()))
    }
}

/// The elements of a sequence: floats while every element so far is one.
pub struct Sequence<'py> {
    to: ToPython<'py>,
    floats: Vec<f64>,
    objects: Option<Vec<PyObject>>,
    variant: Option<&'static str>,
}

impl<'py> Sequence<'py> {
    fn new(to: ToPython<'py>, len: Option<usize>, variant: Option<&'static str>) -> Self {
        Sequence { to, floats: Vec::with_capacity(len.unwrap_or(0)), objects: None, variant }
    }

    fn push(&mut self, value: Out) -> Result<(), Error> {
        let py = self.to.py;
        match (&mut self.objects, value) {
            (None, Out::Float(x)) if self.to.arrays == Arrays::Numpy => self.floats.push(x),
            (None, value) => {
                let mut objects: Vec<PyObject> =
                    self.floats.drain(..).map(|x| x.into_py_any(py)).collect::<PyResult<_>>()?;
                objects.push(value.into_object(py)?);
                self.objects = Some(objects);
            }
            (Some(objects), value) => objects.push(value.into_object(py)?),
        }
        Ok(())
    }

    fn finish(self) -> Result<Out, Error> {
        let py = self.to.py;
        let made = match self.objects {
            None if !self.floats.is_empty() => self.floats.into_pyarray(py).into_any().unbind(),
            None => PyList::empty(py).into_any().unbind(),
            Some(objects) => PyList::new(py, objects)?.into_any().unbind(),
        };
        match self.variant {
            Some(v) => self.to.tagged(v, Out::Object(made)),
            None => Ok(Out::Object(made)),
        }
    }
}

/// The entries of a map or struct.
pub struct Map<'py> {
    to: ToPython<'py>,
    dict: Bound<'py, PyDict>,
    key: Option<PyObject>,
    variant: Option<&'static str>,
}

impl<'py> Map<'py> {
    fn new(to: ToPython<'py>, variant: Option<&'static str>) -> Self {
        Map { to, dict: PyDict::new(to.py), key: None, variant }
    }

    fn finish(self) -> Result<Out, Error> {
        let made = Out::Object(self.dict.into_any().unbind());
        match self.variant {
            Some(v) => self.to.tagged(v, made),
            None => Ok(made),
        }
    }
}

impl<'py> ser::Serializer for ToPython<'py> {
    type Ok = Out;
    type Error = Error;
    type SerializeSeq = Sequence<'py>;
    type SerializeTuple = Sequence<'py>;
    type SerializeTupleStruct = Sequence<'py>;
    type SerializeTupleVariant = Sequence<'py>;
    type SerializeMap = Map<'py>;
    type SerializeStruct = Map<'py>;
    type SerializeStructVariant = Map<'py>;

    fn serialize_bool(self, v: bool) -> Result<Out, Error> {
        self.object(v)
    }
    fn serialize_i8(self, v: i8) -> Result<Out, Error> {
        self.object(v)
    }
    fn serialize_i16(self, v: i16) -> Result<Out, Error> {
        self.object(v)
    }
    fn serialize_i32(self, v: i32) -> Result<Out, Error> {
        self.object(v)
    }
    fn serialize_i64(self, v: i64) -> Result<Out, Error> {
        self.object(v)
    }
    fn serialize_u8(self, v: u8) -> Result<Out, Error> {
        self.object(v)
    }
    fn serialize_u16(self, v: u16) -> Result<Out, Error> {
        self.object(v)
    }
    fn serialize_u32(self, v: u32) -> Result<Out, Error> {
        self.object(v)
    }
    fn serialize_u64(self, v: u64) -> Result<Out, Error> {
        self.object(v)
    }
    fn serialize_f32(self, v: f32) -> Result<Out, Error> {
        self.serialize_f64(f64::from(v))
    }
    /// A non-finite number is `None`, as in the CLI's JSON (`null`).
    fn serialize_f64(self, v: f64) -> Result<Out, Error> {
        if v.is_finite() { Ok(Out::Float(v)) } else { self.none() }
    }
    fn serialize_char(self, v: char) -> Result<Out, Error> {
        self.object(v.to_string())
    }
    fn serialize_str(self, v: &str) -> Result<Out, Error> {
        self.object(v)
    }
    fn serialize_bytes(self, v: &[u8]) -> Result<Out, Error> {
        self.object(v.to_vec())
    }
    fn serialize_none(self) -> Result<Out, Error> {
        self.none()
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<Out, Error> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<Out, Error> {
        self.none()
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<Out, Error> {
        self.none()
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, variant: &'static str) -> Result<Out, Error> {
        self.object(variant)
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(self, _: &'static str, value: &T) -> Result<Out, Error> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        value: &T,
    ) -> Result<Out, Error> {
        let inner = value.serialize(self)?;
        self.tagged(variant, inner)
    }
    fn serialize_seq(self, len: Option<usize>) -> Result<Sequence<'py>, Error> {
        Ok(Sequence::new(self, len, None))
    }
    fn serialize_tuple(self, len: usize) -> Result<Sequence<'py>, Error> {
        Ok(Sequence::new(self, Some(len), None))
    }
    fn serialize_tuple_struct(self, _: &'static str, len: usize) -> Result<Sequence<'py>, Error> {
        Ok(Sequence::new(self, Some(len), None))
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        len: usize,
    ) -> Result<Sequence<'py>, Error> {
        Ok(Sequence::new(self, Some(len), Some(variant)))
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Map<'py>, Error> {
        Ok(Map::new(self, None))
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Map<'py>, Error> {
        Ok(Map::new(self, None))
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        _: usize,
    ) -> Result<Map<'py>, Error> {
        Ok(Map::new(self, Some(variant)))
    }
}

impl ser::SerializeSeq for Sequence<'_> {
    type Ok = Out;
    type Error = Error;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Error> {
        let out = value.serialize(self.to)?;
        self.push(out)
    }
    fn end(self) -> Result<Out, Error> {
        self.finish()
    }
}

impl ser::SerializeTuple for Sequence<'_> {
    type Ok = Out;
    type Error = Error;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Error> {
        ser::SerializeSeq::serialize_element(self, value)
    }
    fn end(self) -> Result<Out, Error> {
        self.finish()
    }
}

impl ser::SerializeTupleStruct for Sequence<'_> {
    type Ok = Out;
    type Error = Error;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Error> {
        ser::SerializeSeq::serialize_element(self, value)
    }
    fn end(self) -> Result<Out, Error> {
        self.finish()
    }
}

impl ser::SerializeTupleVariant for Sequence<'_> {
    type Ok = Out;
    type Error = Error;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Error> {
        ser::SerializeSeq::serialize_element(self, value)
    }
    fn end(self) -> Result<Out, Error> {
        self.finish()
    }
}

/// Map keys as `serde_json` writes them: strings, numbers and booleans as their text.
struct Key<'py>(Python<'py>);

impl Key<'_> {
    fn text(&self, text: impl Display) -> Result<PyObject, Error> {
        Ok(text.to_string().into_py_any(self.0)?)
    }
}

impl ser::Serializer for Key<'_> {
    type Ok = PyObject;
    type Error = Error;
    type SerializeSeq = Impossible<PyObject, Error>;
    type SerializeTuple = Impossible<PyObject, Error>;
    type SerializeTupleStruct = Impossible<PyObject, Error>;
    type SerializeTupleVariant = Impossible<PyObject, Error>;
    type SerializeMap = Impossible<PyObject, Error>;
    type SerializeStruct = Impossible<PyObject, Error>;
    type SerializeStructVariant = Impossible<PyObject, Error>;

    fn serialize_bool(self, v: bool) -> Result<PyObject, Error> {
        self.text(v)
    }
    fn serialize_i8(self, v: i8) -> Result<PyObject, Error> {
        self.text(v)
    }
    fn serialize_i16(self, v: i16) -> Result<PyObject, Error> {
        self.text(v)
    }
    fn serialize_i32(self, v: i32) -> Result<PyObject, Error> {
        self.text(v)
    }
    fn serialize_i64(self, v: i64) -> Result<PyObject, Error> {
        self.text(v)
    }
    fn serialize_u8(self, v: u8) -> Result<PyObject, Error> {
        self.text(v)
    }
    fn serialize_u16(self, v: u16) -> Result<PyObject, Error> {
        self.text(v)
    }
    fn serialize_u32(self, v: u32) -> Result<PyObject, Error> {
        self.text(v)
    }
    fn serialize_u64(self, v: u64) -> Result<PyObject, Error> {
        self.text(v)
    }
    fn serialize_f32(self, v: f32) -> Result<PyObject, Error> {
        self.text(v)
    }
    fn serialize_f64(self, v: f64) -> Result<PyObject, Error> {
        self.text(v)
    }
    fn serialize_char(self, v: char) -> Result<PyObject, Error> {
        self.text(v)
    }
    fn serialize_str(self, v: &str) -> Result<PyObject, Error> {
        self.text(v)
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<PyObject, Error> {
        Err(ser::Error::custom("a map key must be a string"))
    }
    fn serialize_none(self) -> Result<PyObject, Error> {
        Err(ser::Error::custom("a map key must be a string"))
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<PyObject, Error> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<PyObject, Error> {
        Err(ser::Error::custom("a map key must be a string"))
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<PyObject, Error> {
        Err(ser::Error::custom("a map key must be a string"))
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, variant: &'static str) -> Result<PyObject, Error> {
        self.text(variant)
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(self, _: &'static str, value: &T) -> Result<PyObject, Error> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<PyObject, Error> {
        Err(ser::Error::custom("a map key must be a string"))
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, Error> {
        Err(ser::Error::custom("a map key must be a string"))
    }
    fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, Error> {
        Err(ser::Error::custom("a map key must be a string"))
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Self::SerializeTupleStruct, Error> {
        Err(ser::Error::custom("a map key must be a string"))
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, Error> {
        Err(ser::Error::custom("a map key must be a string"))
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, Error> {
        Err(ser::Error::custom("a map key must be a string"))
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self::SerializeStruct, Error> {
        Err(ser::Error::custom("a map key must be a string"))
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, Error> {
        Err(ser::Error::custom("a map key must be a string"))
    }
}

impl ser::SerializeMap for Map<'_> {
    type Ok = Out;
    type Error = Error;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<(), Error> {
        self.key = Some(key.serialize(Key(self.to.py))?);
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Error> {
        let key = self.key.take().ok_or_else(|| <Error as ser::Error>::custom("a map value without a key"))?;
        let value = value.serialize(self.to)?.into_object(self.to.py)?;
        self.dict.set_item(key, value)?;
        Ok(())
    }
    fn end(self) -> Result<Out, Error> {
        self.finish()
    }
}

impl ser::SerializeStruct for Map<'_> {
    type Ok = Out;
    type Error = Error;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, key: &'static str, value: &T) -> Result<(), Error> {
        let value = value.serialize(self.to)?.into_object(self.to.py)?;
        self.dict.set_item(key, value)?;
        Ok(())
    }
    fn end(self) -> Result<Out, Error> {
        self.finish()
    }
}

impl ser::SerializeStructVariant for Map<'_> {
    type Ok = Out;
    type Error = Error;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, key: &'static str, value: &T) -> Result<(), Error> {
        ser::SerializeStruct::serialize_field(self, key, value)
    }
    fn end(self) -> Result<Out, Error> {
        self.finish()
    }
}

/// A result document built entry by entry (each entry converted as [`to_python`] converts it).
pub struct Document<'py> {
    py: Python<'py>,
    dict: Bound<'py, PyDict>,
}

impl<'py> Document<'py> {
    /// An empty document.
    pub fn new(py: Python<'py>) -> Self {
        Document { py, dict: PyDict::new(py) }
    }

    /// The document with `key` set to `value`.
    pub fn with<T: Serialize + ?Sized>(self, key: &str, value: &T) -> PyResult<Self> {
        self.dict.set_item(key, to_python(self.py, value, Arrays::Numpy)?)?;
        Ok(self)
    }

    /// The document as a Python dict.
    pub fn finish(self) -> PyObject {
        self.dict.into_any().unbind()
    }
}
