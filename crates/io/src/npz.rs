//! NumPy `.npy` arrays in `.npz` archives (what `numpy.savez` writes), read and written through `npyz`.

use std::collections::BTreeMap;
use std::io::{Read, Seek};
use std::path::Path;

use npyz::npz::{NpzArchive, NpzWriter};
use npyz::{TypeChar, WriterBuilder};

use crate::error::{format_error, IoContext};
use crate::{Error, Result};

/// The largest array this reader accepts (bytes); real SMPL-X arrays are below 100 MB.
pub const MAX_ARRAY_BYTES: u64 = 4 << 30;

/// The elements of an array, in C (row-major) order.
#[derive(Clone, Debug, PartialEq)]
pub enum Data {
    /// `float32`
    F32(Vec<f32>),
    /// `float64`
    F64(Vec<f64>),
    /// `int32`
    I32(Vec<i32>),
    /// `int64`
    I64(Vec<i64>),
    /// `uint8`
    U8(Vec<u8>),
    /// `uint32`
    U32(Vec<u32>),
    /// `uint64`
    U64(Vec<u64>),
    /// `bool`
    Bool(Vec<bool>),
}

/// An n-dimensional array: shape and row-major data.
#[derive(Clone, Debug, PartialEq)]
pub struct Array {
    /// Extent of each axis.
    pub shape: Vec<usize>,
    /// The elements, `shape.iter().product()` of them.
    pub data: Data,
}

/// An array the reader left out, and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Skipped {
    /// The array's name in the archive.
    pub name: String,
    /// Why it was left out (e.g. a pickled Python object).
    pub reason: String,
}

/// The arrays of an `.npz` archive by name, plus those that could not be read as numbers.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Npz {
    /// The numeric arrays.
    pub arrays: BTreeMap<String, Array>,
    /// Arrays left out (object dtypes, strings, …).
    pub skipped: Vec<Skipped>,
}

impl Array {
    /// A float32 array; fails if `data.len()` does not match `shape`.
    ///
    /// # Errors
    /// [`Error::Shape`] when `data.len()` is not the product of `shape`.
    pub fn f32(shape: &[usize], data: Vec<f32>) -> Result<Self> {
        Self::new(shape, Data::F32(data))
    }

    /// A float64 array; fails if `data.len()` does not match `shape`.
    ///
    /// # Errors
    /// [`Error::Shape`] when `data.len()` is not the product of `shape`.
    pub fn f64(shape: &[usize], data: Vec<f64>) -> Result<Self> {
        Self::new(shape, Data::F64(data))
    }

    /// An int64 array; fails if `data.len()` does not match `shape`.
    ///
    /// # Errors
    /// [`Error::Shape`] when `data.len()` is not the product of `shape`.
    pub fn i64(shape: &[usize], data: Vec<i64>) -> Result<Self> {
        Self::new(shape, Data::I64(data))
    }

    /// An array of any element type; fails if its length does not match `shape`.
    ///
    /// # Errors
    /// [`Error::Shape`] when `data.len()` is not the product of `shape`.
    pub fn new(shape: &[usize], data: Data) -> Result<Self> {
        let a = Self {
            shape: shape.to_vec(),
            data,
        };
        if a.data.len() != a.shape.iter().product::<usize>() {
            return Err(Error::Shape {
                what: "array".into(),
                expected: format!(
                    "{} elements for shape {:?}",
                    a.shape.iter().product::<usize>(),
                    a.shape
                ),
                got: a.data.len().to_string(),
            });
        }
        Ok(a)
    }

    /// Number of elements.
    pub fn len(&self) -> usize {
        self.data.len()
    }

    /// Whether the array has no elements.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The elements as `f32` (integers and bools converted; float64 rounded).
    pub fn to_f32(&self) -> Vec<f32> {
        // Direct paths for the float types: a real posedirs has 15 M elements, no f64 copy wanted.
        match &self.data {
            Data::F32(v) => v.clone(),
            Data::F64(v) => v.iter().map(|&x| x as f32).collect(),
            _ => self.to_f64().into_iter().map(|x| x as f32).collect(),
        }
    }

    /// The elements as `f64`.
    pub fn to_f64(&self) -> Vec<f64> {
        match &self.data {
            Data::F32(v) => v.iter().map(|&x| f64::from(x)).collect(),
            Data::F64(v) => v.clone(),
            Data::I32(v) => v.iter().map(|&x| f64::from(x)).collect(),
            Data::I64(v) => v.iter().map(|&x| x as f64).collect(),
            Data::U8(v) => v.iter().map(|&x| f64::from(x)).collect(),
            Data::U32(v) => v.iter().map(|&x| f64::from(x)).collect(),
            Data::U64(v) => v.iter().map(|&x| x as f64).collect(),
            Data::Bool(v) => v.iter().map(|&x| f64::from(u8::from(x))).collect(),
        }
    }

    /// The elements as `i64`; fails on floats that are not whole numbers and on values beyond `i64`.
    ///
    /// # Errors
    /// [`Error::Value`] on a float that is not a whole number (or not below 9·10¹⁵ in magnitude) and on a `uint64`
    /// above `i64::MAX`.
    pub fn to_i64(&self) -> Result<Vec<i64>> {
        let bad = |what: String| Error::Value {
            what: "integer array".into(),
            message: what,
        };
        Ok(match &self.data {
            Data::I32(v) => v.iter().map(|&x| i64::from(x)).collect(),
            Data::I64(v) => v.clone(),
            Data::U8(v) => v.iter().map(|&x| i64::from(x)).collect(),
            Data::U32(v) => v.iter().map(|&x| i64::from(x)).collect(),
            Data::U64(v) => v
                .iter()
                .map(|&x| i64::try_from(x).map_err(|_| bad(format!("{x} exceeds i64"))))
                .collect::<Result<_>>()?,
            Data::Bool(v) => v.iter().map(|&x| i64::from(x)).collect(),
            Data::F32(_) | Data::F64(_) => self
                .to_f64()
                .into_iter()
                .map(|x| {
                    if x.fract() == 0.0 && x.abs() < 9.0e15 {
                        Ok(x as i64)
                    } else {
                        Err(bad(format!("{x} is not an integer")))
                    }
                })
                .collect::<Result<_>>()?,
        })
    }
}

impl Data {
    /// Number of elements.
    pub fn len(&self) -> usize {
        match self {
            Data::F32(v) => v.len(),
            Data::F64(v) => v.len(),
            Data::I32(v) => v.len(),
            Data::I64(v) => v.len(),
            Data::U8(v) => v.len(),
            Data::U32(v) => v.len(),
            Data::U64(v) => v.len(),
            Data::Bool(v) => v.len(),
        }
    }

    /// Whether there are no elements.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl Npz {
    /// Reads an `.npz` file. Arrays of numbers and bools are read; others (pickled objects such as the
    /// `joint2num` of SMPL-X files, strings) are listed in [`Npz::skipped`]. Every declared array size is checked
    /// against the archive entry's size and [`MAX_ARRAY_BYTES`] before anything is allocated.
    ///
    /// # Errors
    /// [`Error::Io`] when the file cannot be opened; otherwise as [`Npz::from_reader`].
    pub fn read(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let file = std::fs::File::open(path).at(path)?;
        Self::from_reader(std::io::BufReader::new(file))
    }

    /// [`Npz::read`] from bytes in memory.
    ///
    /// # Errors
    /// As [`Npz::from_reader`].
    pub fn from_bytes(bytes: &[u8]) -> Result<Self> {
        Self::from_reader(std::io::Cursor::new(bytes))
    }

    /// [`Npz::read`] from any seekable reader.
    ///
    /// # Errors
    /// [`Error::Format`] when the input is not a zip archive or an entry is not a readable `.npy` array;
    /// [`Error::TooLarge`] when an array declares more bytes than its entry holds or than [`MAX_ARRAY_BYTES`].
    pub fn from_reader<R: Read + Seek>(reader: R) -> Result<Self> {
        let mut archive = NpzArchive::new(reader)
            .map_err(|e| format_error("npz", format!("not a zip archive: {e}")))?;
        let names: Vec<String> = archive.array_names().map(str::to_owned).collect();
        let mut out = Npz::default();
        for name in names {
            let entry_size = archive
                .zip_archive()
                .by_name(&npyz::npz::file_name_from_array_name(&name))
                .map_err(|e| format_error("npz", format!("{name}: {e}")))?
                .size();
            let file = archive
                .by_name(&name)
                .map_err(|e| format_error("npz", format!("{name}: bad npy header: {e}")))?
                .ok_or_else(|| format_error("npz", format!("{name}: listed but missing")))?;
            match read_array(file, &name, entry_size)? {
                Ok(a) => {
                    out.arrays.insert(name, a);
                }
                Err(reason) => out.skipped.push(Skipped { name, reason }),
            }
        }
        Ok(out)
    }

    /// The array called `name`.
    pub fn get(&self, name: &str) -> Option<&Array> {
        self.arrays.get(name)
    }

    /// Adds or replaces an array.
    pub fn insert(&mut self, name: impl Into<String>, array: Array) {
        self.arrays.insert(name.into(), array);
    }

    /// Writes all arrays as an uncompressed `.npz` (as `numpy.savez`), atomically.
    ///
    /// # Errors
    /// As [`Npz::to_bytes`]; [`Error::Io`] when the file cannot be written.
    pub fn write(&self, path: impl AsRef<Path>) -> Result<()> {
        let bytes = self.to_bytes()?;
        crate::write_atomic(path, &bytes)
    }

    /// The `.npz` file as bytes.
    ///
    /// # Errors
    /// [`Error::Stream`] when the `.npy` or zip writer fails, e.g. on an array whose data does not fill its shape
    /// (the fields are public, so [`Array::new`]'s check can be bypassed).
    pub fn to_bytes(&self) -> Result<Vec<u8>> {
        let mut cursor = std::io::Cursor::new(Vec::new());
        {
            let mut w = NpzWriter::new(&mut cursor);
            let opts = || {
                npyz::zip::write::FileOptions::default()
                    .compression_method(npyz::zip::CompressionMethod::Stored)
            };
            for (name, a) in &self.arrays {
                let shape: Vec<u64> = a.shape.iter().map(|&d| d as u64).collect();
                macro_rules! put {
                    ($t:ty, $v:expr) => {{
                        let mut out = w
                            .array::<$t>(name, opts())?
                            .default_dtype()
                            .shape(&shape)
                            .begin_nd()?;
                        out.extend($v.iter().copied())?;
                        out.finish()?;
                    }};
                }
                match &a.data {
                    Data::F32(v) => put!(f32, v),
                    Data::F64(v) => put!(f64, v),
                    Data::I32(v) => put!(i32, v),
                    Data::I64(v) => put!(i64, v),
                    Data::U8(v) => put!(u8, v),
                    Data::U32(v) => put!(u32, v),
                    Data::U64(v) => put!(u64, v),
                    Data::Bool(v) => put!(bool, v),
                }
            }
            w.zip_writer()
                .finish()
                .map_err(|e| Error::Stream(e.into()))?;
        }
        Ok(cursor.into_inner())
    }
}

/// One array, `Ok(Err(reason))` when its dtype is not numeric.
fn read_array<R: Read>(
    file: npyz::NpyFile<R>,
    name: &str,
    entry_size: u64,
) -> Result<std::result::Result<Array, String>> {
    if file.uses_pickled_array() {
        return Ok(Err("pickled Python objects (dtype 'O')".into()));
    }
    let npyz::DType::Plain(ts) = file.dtype() else {
        return Ok(Err(format!("structured dtype {:?}", file.dtype())));
    };
    let shape: Vec<usize> = file
        .shape()
        .iter()
        .map(|&d| usize::try_from(d).unwrap_or(usize::MAX))
        .collect();
    let count = shape
        .iter()
        .try_fold(1u64, |acc, &d| acc.checked_mul(d as u64));
    let bytes = count.and_then(|c| c.checked_mul(ts.num_bytes().unwrap_or(usize::MAX) as u64));
    let limit = entry_size.min(MAX_ARRAY_BYTES);
    match bytes {
        Some(b) if b <= limit => {}
        _ => {
            return Err(Error::TooLarge {
                what: format!("npz array {name} of shape {shape:?}"),
                claimed: bytes.unwrap_or(u64::MAX),
                limit,
            })
        }
    }
    let fortran = file.order() == npyz::Order::Fortran;
    let bad = |e: std::io::Error| format_error("npz", format!("{name}: {e}"));
    let data = match (ts.type_char(), ts.size_field()) {
        (TypeChar::Float, 4) => Data::F32(file.into_vec().map_err(bad)?),
        (TypeChar::Float, 8) => Data::F64(file.into_vec().map_err(bad)?),
        (TypeChar::Int, 4) => Data::I32(file.into_vec().map_err(bad)?),
        (TypeChar::Int, 8) => Data::I64(file.into_vec().map_err(bad)?),
        (TypeChar::Uint, 1) => Data::U8(file.into_vec().map_err(bad)?),
        (TypeChar::Uint, 4) => Data::U32(file.into_vec().map_err(bad)?),
        (TypeChar::Uint, 8) => Data::U64(file.into_vec().map_err(bad)?),
        (TypeChar::Bool, 1) => Data::Bool(file.into_vec().map_err(bad)?),
        _ => return Ok(Err(format!("unsupported dtype {ts}"))),
    };
    let mut array = Array::new(&shape, data)?;
    if fortran && shape.len() > 1 {
        array = fortran_to_c(array);
    }
    Ok(Ok(array))
}

/// Reorders a column-major array into row-major order (same shape).
fn fortran_to_c(a: Array) -> Array {
    let shape = a.shape.clone();
    let n = a.len();
    // Element at C index i has Fortran index f(i): reverse the axis roles.
    let order: Vec<usize> = (0..n)
        .map(|mut i| {
            let mut f = 0;
            let mut stride = 1;
            let mut idx = vec![0; shape.len()];
            for ax in (0..shape.len()).rev() {
                idx[ax] = i % shape[ax];
                i /= shape[ax];
            }
            for (ax, &d) in shape.iter().enumerate() {
                f += idx[ax] * stride;
                stride *= d;
            }
            f
        })
        .collect();
    macro_rules! pick {
        ($v:expr) => {
            order.iter().map(|&f| $v[f]).collect()
        };
    }
    let data = match &a.data {
        Data::F32(v) => Data::F32(pick!(v)),
        Data::F64(v) => Data::F64(pick!(v)),
        Data::I32(v) => Data::I32(pick!(v)),
        Data::I64(v) => Data::I64(pick!(v)),
        Data::U8(v) => Data::U8(pick!(v)),
        Data::U32(v) => Data::U32(pick!(v)),
        Data::U64(v) => Data::U64(pick!(v)),
        Data::Bool(v) => Data::Bool(pick!(v)),
    };
    Array { shape, data }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_of_every_dtype() {
        let mut npz = Npz::default();
        npz.insert(
            "f32",
            Array::f32(&[2, 3], vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.5]).unwrap(),
        );
        npz.insert(
            "f64",
            Array::f64(&[4], vec![0.1, -2.0, 1e300, 0.0]).unwrap(),
        );
        npz.insert(
            "i64",
            Array::i64(&[2, 2, 1], vec![1, -2, 3, i64::MAX]).unwrap(),
        );
        npz.insert("u8", Array::new(&[3], Data::U8(vec![0, 7, 255])).unwrap());
        npz.insert("i32", Array::new(&[1], Data::I32(vec![-5])).unwrap());
        npz.insert(
            "u32",
            Array::new(&[2], Data::U32(vec![1, u32::MAX])).unwrap(),
        );
        npz.insert(
            "b",
            Array::new(&[2], Data::Bool(vec![true, false])).unwrap(),
        );
        npz.insert("scalar", Array::f64(&[], vec![3.5]).unwrap());
        let back = Npz::from_bytes(&npz.to_bytes().unwrap()).unwrap();
        assert_eq!(back, npz);
    }

    #[test]
    fn shapes_must_match() {
        assert!(matches!(
            Array::f32(&[2, 2], vec![1.0; 3]),
            Err(Error::Shape { .. })
        ));
        assert!(Array::f64(&[2], vec![0.5, 1.0]).unwrap().to_i64().is_err());
    }

    #[test]
    fn garbage_is_an_error_not_a_panic() {
        assert!(matches!(
            Npz::from_bytes(b"not a zip"),
            Err(Error::Format { .. })
        ));
        assert!(Npz::from_bytes(&[]).is_err());
    }
}
