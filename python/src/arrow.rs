//! A table as Arrow, through the Arrow C data and C stream interfaces
//! (the PyCapsule protocol: `__arrow_c_array__`, `__arrow_c_stream__`),
//! so that pyarrow, polars, duckdb and any other Arrow reader take it with
//! neither of them a dependency here.
//!
//! Written by hand over arrow-rs's `ffi`: four column types need ~200 lines,
//! where arrow-array with `ffi` took 189 s more to build on this project's
//! 2-core machines (its chrono, half and num trees), doubling the wheel's build.

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::ptr;

/// The C data interface's schema (Arrow's `struct ArrowSchema`).
#[repr(C)]
pub struct Schema {
    format: *const c_char,
    name: *const c_char,
    metadata: *const c_char,
    flags: i64,
    n_children: i64,
    children: *mut *mut Schema,
    dictionary: *mut Schema,
    release: Option<unsafe extern "C" fn(*mut Schema)>,
    private_data: *mut c_void,
}

/// The C data interface's array (Arrow's `struct ArrowArray`).
#[repr(C)]
pub struct Array {
    length: i64,
    null_count: i64,
    offset: i64,
    n_buffers: i64,
    n_children: i64,
    buffers: *mut *const c_void,
    children: *mut *mut Array,
    dictionary: *mut Array,
    release: Option<unsafe extern "C" fn(*mut Array)>,
    private_data: *mut c_void,
}

/// The C stream interface's stream (Arrow's `struct ArrowArrayStream`).
#[repr(C)]
pub struct Stream {
    get_schema: Option<unsafe extern "C" fn(*mut Stream, *mut Schema) -> c_int>,
    get_next: Option<unsafe extern "C" fn(*mut Stream, *mut Array) -> c_int>,
    get_last_error: Option<unsafe extern "C" fn(*mut Stream) -> *const c_char>,
    release: Option<unsafe extern "C" fn(*mut Stream)>,
    private_data: *mut c_void,
}

// Each owns what its pointers point to (in its private data), and the
// interface lets a consumer release it on any thread.
unsafe impl Send for Schema {}
unsafe impl Send for Array {}
unsafe impl Send for Stream {}

/// A column's values, as Arrow lays them out.
#[derive(Clone)]
pub enum Values {
    Float(Vec<f64>),
    Int(Vec<i64>),
    /// a flag per row, `None` where missing (the CSV's empty cell)
    Bool(Vec<Option<bool>>),
    Text(Vec<Option<String>>),
}

/// One record batch: its columns by name, each `rows` long.
#[derive(Clone)]
pub struct Batch {
    pub columns: Vec<(String, Values)>,
    pub rows: usize,
}

/// A batch's fields: names and Arrow formats.
pub type Fields = Vec<(String, &'static str)>;

impl Batch {
    pub fn fields(&self) -> Fields {
        self.columns
            .iter()
            .map(|(n, v)| (n.clone(), format(v)))
            .collect()
    }
}

const NULLABLE: i64 = 2;

/// What a schema node owns.
struct SchemaOwn {
    _format: CString,
    _name: CString,
    children: Vec<*mut Schema>,
}

unsafe extern "C" fn release_schema(s: *mut Schema) {
    // SAFETY: `s` is a schema made by `schema_node` (or a consumer's move
    // of one), released at most once: a consumer that moves one sets the
    // original's `release` to null.
    unsafe {
        let own = Box::from_raw((*s).private_data.cast::<SchemaOwn>());
        for &c in &own.children {
            drop(Box::from_raw(c));
        }
        (*s).release = None;
    }
}

fn schema_node(format: &str, name: &str, flags: i64, children: Vec<Schema>) -> Schema {
    // (a NUL would end a name early in C: names here are the CSV's)
    let name = CString::new(name.replace('\0', " ")).expect("NUL replaced");
    let format = CString::new(format).expect("formats have no NUL");
    let mut kids: Vec<*mut Schema> = children
        .into_iter()
        .map(|c| Box::into_raw(Box::new(c)))
        .collect();
    let n = kids.len() as i64;
    // (a vector's buffer and a CString's bytes stay put when they move)
    let (fmt, nm, ptrs) = (format.as_ptr(), name.as_ptr(), kids.as_mut_ptr());
    let own = Box::new(SchemaOwn {
        _format: format,
        _name: name,
        children: kids,
    });
    Schema {
        format: fmt,
        name: nm,
        metadata: ptr::null(),
        flags,
        n_children: n,
        children: if n == 0 { ptr::null_mut() } else { ptrs },
        dictionary: ptr::null_mut(),
        release: Some(release_schema),
        private_data: Box::into_raw(own).cast(),
    }
}

/// A buffer, kept in its own type so that it has its type's alignment.
enum Buf {
    F64(Vec<f64>),
    I64(Vec<i64>),
    I32(Vec<i32>),
    U8(Vec<u8>),
}

impl Buf {
    fn ptr(&self) -> *const c_void {
        match self {
            Buf::F64(v) => v.as_ptr().cast(),
            Buf::I64(v) => v.as_ptr().cast(),
            Buf::I32(v) => v.as_ptr().cast(),
            Buf::U8(v) => v.as_ptr().cast(),
        }
    }
}

/// What an array node owns: its buffers and its children.
struct ArrayOwn {
    _data: Vec<Buf>,
    _buffers: Vec<*const c_void>,
    children: Vec<*mut Array>,
}

unsafe extern "C" fn release_array(a: *mut Array) {
    // SAFETY: as `release_schema`'s, for arrays made by `array_node`.
    unsafe {
        let own = Box::from_raw((*a).private_data.cast::<ArrayOwn>());
        for &c in &own.children {
            drop(Box::from_raw(c));
        }
        (*a).release = None;
    }
}

/// `buffers`: each `None` (an absent validity bitmap) or its data.
fn array_node(len: usize, nulls: usize, buffers: Vec<Option<Buf>>, kids: Vec<Array>) -> Array {
    let mut ptrs: Vec<*const c_void> = buffers
        .iter()
        .map(|b| b.as_ref().map_or(ptr::null(), Buf::ptr))
        .collect();
    let mut children: Vec<*mut Array> = kids
        .into_iter()
        .map(|c| Box::into_raw(Box::new(c)))
        .collect();
    let (nb, nc) = (ptrs.len() as i64, children.len() as i64);
    let (bp, cp) = (ptrs.as_mut_ptr(), children.as_mut_ptr());
    let own = Box::new(ArrayOwn {
        _data: buffers.into_iter().flatten().collect(),
        _buffers: ptrs,
        children,
    });
    Array {
        length: len as i64,
        null_count: nulls as i64,
        offset: 0,
        n_buffers: nb,
        n_children: nc,
        buffers: bp,
        children: if nc == 0 { ptr::null_mut() } else { cp },
        dictionary: ptr::null_mut(),
        release: Some(release_array),
        private_data: Box::into_raw(own).cast(),
    }
}

/// Bits, least significant first, as Arrow's bitmaps are.
fn bitmap(bits: impl Iterator<Item = bool>, len: usize) -> Buf {
    let mut out = vec![0u8; len.div_ceil(8)];
    for (i, b) in bits.enumerate() {
        if b {
            out[i / 8] |= 1 << (i % 8);
        }
    }
    Buf::U8(out)
}

/// The validity bitmap, absent where nothing is missing.
fn validity<T>(v: &[Option<T>]) -> (usize, Option<Buf>) {
    let nulls = v.iter().filter(|x| x.is_none()).count();
    let map = (nulls > 0).then(|| bitmap(v.iter().map(Option::is_some), v.len()));
    (nulls, map)
}

fn format(values: &Values) -> &'static str {
    match values {
        Values::Float(_) => "g",
        Values::Int(_) => "l",
        Values::Bool(_) => "b",
        Values::Text(_) => "u",
    }
}

fn column(values: Values) -> Array {
    match values {
        Values::Float(v) => array_node(v.len(), 0, vec![None, Some(Buf::F64(v))], vec![]),
        Values::Int(v) => array_node(v.len(), 0, vec![None, Some(Buf::I64(v))], vec![]),
        Values::Bool(v) => {
            let (nulls, valid) = validity(&v);
            let bits = bitmap(v.iter().map(|b| b.unwrap_or(false)), v.len());
            array_node(v.len(), nulls, vec![valid, Some(bits)], vec![])
        }
        Values::Text(v) => {
            let (nulls, valid) = validity(&v);
            let mut offsets = Vec::with_capacity(v.len() + 1);
            let mut data = Vec::new();
            offsets.push(0i32);
            for s in &v {
                data.extend_from_slice(s.as_deref().unwrap_or("").as_bytes());
                offsets.push(i32::try_from(data.len()).unwrap_or(i32::MAX));
            }
            let buffers = vec![valid, Some(Buf::I32(offsets)), Some(Buf::U8(data))];
            array_node(v.len(), nulls, buffers, vec![])
        }
    }
}

/// A batch's schema: a struct of one nullable field per column.
pub fn schema(fields: &Fields) -> Schema {
    let fields = fields
        .iter()
        .map(|(name, f)| schema_node(f, name, NULLABLE, vec![]))
        .collect();
    schema_node("+s", "", 0, fields)
}

/// The batch as a struct array.
pub fn array(batch: Batch) -> Array {
    let columns = batch.columns.into_iter().map(|(_, v)| column(v)).collect();
    array_node(batch.rows, 0, vec![None], columns)
}

/// The stream's state: its fields, and its one batch until taken.
struct StreamOwn {
    fields: Fields,
    batch: Option<Batch>,
}

unsafe extern "C" fn stream_schema(s: *mut Stream, out: *mut Schema) -> c_int {
    // SAFETY: `s` is a live stream made by `stream`; `out` is the
    // consumer's to fill.
    unsafe {
        let own = &*(*s).private_data.cast::<StreamOwn>();
        out.write(schema(&own.fields));
    }
    0
}

unsafe extern "C" fn stream_next(s: *mut Stream, out: *mut Array) -> c_int {
    // SAFETY: as `stream_schema`'s; the end is an array released already.
    unsafe {
        let own = &mut *(*s).private_data.cast::<StreamOwn>();
        match own.batch.take() {
            Some(b) => out.write(array(b)),
            None => out.write(Array {
                length: 0,
                null_count: 0,
                offset: 0,
                n_buffers: 0,
                n_children: 0,
                buffers: ptr::null_mut(),
                children: ptr::null_mut(),
                dictionary: ptr::null_mut(),
                release: None,
                private_data: ptr::null_mut(),
            }),
        }
    }
    0
}

unsafe extern "C" fn stream_error(_: *mut Stream) -> *const c_char {
    ptr::null()
}

unsafe extern "C" fn release_stream(s: *mut Stream) {
    // SAFETY: made by `stream`, released once.
    unsafe {
        drop(Box::from_raw((*s).private_data.cast::<StreamOwn>()));
        (*s).release = None;
    }
}

/// A stream of the one batch.
pub fn stream(batch: Batch) -> Stream {
    let own = Box::new(StreamOwn {
        fields: batch.fields(),
        batch: Some(batch),
    });
    Stream {
        get_schema: Some(stream_schema),
        get_next: Some(stream_next),
        get_last_error: Some(stream_error),
        release: Some(release_stream),
        private_data: Box::into_raw(own).cast(),
    }
}

// A capsule dropped unconsumed releases what it holds; a consumer that
// took it has set `release` to null.
impl Drop for Schema {
    fn drop(&mut self) {
        if let Some(r) = self.release {
            // SAFETY: this schema is live and not yet released
            unsafe { r(self) }
        }
    }
}

impl Drop for Array {
    fn drop(&mut self) {
        if let Some(r) = self.release {
            // SAFETY: as Schema's
            unsafe { r(self) }
        }
    }
}

impl Drop for Stream {
    fn drop(&mut self) {
        if let Some(r) = self.release {
            // SAFETY: as Schema's
            unsafe { r(self) }
        }
    }
}

/// The capsules' names the protocol fixes.
pub const SCHEMA: &CStr = c"arrow_schema";
pub const ARRAY: &CStr = c"arrow_array";
pub const STREAM: &CStr = c"arrow_array_stream";
