//! The FMU-state format: a full snapshot of an instance as bytes (values
//! only, no pointers), the same for FMI 2.0 and 3.0 and for in-memory and
//! serialised states, so a state restores in any instance of the same model
//! and interface (same identifier and GUID / instantiation token).
//!
//! Layout (little-endian throughout):
//!
//! | field | type |
//! |---|---|
//! | magic `EAPFFMUS` | 8 bytes |
//! | format version ([`FORMAT_VERSION`]) | u32 |
//! | total length in bytes, checksum included | u64 |
//! | model identifier, GUID or instantiation token | u16 length + UTF-8 each |
//! | interface (1 co-simulation, 2 model exchange), mode, stale flags | u8, u8, u8 |
//! | time, start time | f64, f64 |
//! | stop time, tolerance | u8 flag + f64 each |
//! | Float64, Int32, Boolean values | u32 count + f64 / i32 / u8 each |
//! | String values | u32 count + (u32 length + bytes) each |
//! | model state | u8 flag + u32 length + bytes ([`super::model::Model::save`]) |
//! | checksum | u64 FNV-1a of all bytes before it |
//!
//! [`encode`] writes a [`StateRecord`]; [`decode`] checks magic, version,
//! length, checksum, identity and counts and returns the record; the
//! instance then checks the mode and rebuilds its model from the bytes.

use super::values::Values;
use std::ffi::CString;

/// Magic bytes at the start of every state.
pub const MAGIC: &[u8; 8] = b"EAPFFMUS";
/// Version of the layout above, including the models' own state; bump on
/// any change. 2: the reactive controller stores its planner's snapshot
/// (constant size) instead of a log of every step (1). 3: the interface
/// byte, `time` as a variable, the declared value order of the spec tables.
/// 4: the controller's integral action state.
pub const FORMAT_VERSION: u32 = 4;
const CHECKSUM_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// FNV-1a, 64 bit, with a chosen offset basis (the state checksum).
pub fn fnv1a64(bytes: &[u8], offset: u64) -> u64 {
    let mut h = offset;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Writes little-endian fields into a byte vector.
#[derive(Default)]
pub struct Writer(pub Vec<u8>);

impl Writer {
    /// A u8.
    pub fn u8(&mut self, x: u8) {
        self.0.push(x);
    }
    /// A u16.
    pub fn u16(&mut self, x: u16) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    /// A u32.
    pub fn u32(&mut self, x: u32) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    /// A u64.
    pub fn u64(&mut self, x: u64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    /// An i32.
    pub fn i32(&mut self, x: i32) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    /// An f64 (bit pattern).
    pub fn f64(&mut self, x: f64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    /// Length-prefixed (u16) bytes; longer input is truncated.
    pub fn short_bytes(&mut self, b: &[u8]) {
        let n = b.len().min(u16::MAX as usize);
        self.u16(n as u16);
        self.0.extend_from_slice(&b[..n]);
    }
    /// Length-prefixed (u32) bytes.
    pub fn bytes(&mut self, b: &[u8]) {
        self.u32(b.len() as u32);
        self.0.extend_from_slice(b);
    }
    /// f64s.
    pub fn f64s(&mut self, xs: &[f64]) {
        xs.iter().for_each(|x| self.f64(*x));
    }
    /// Optional f64 as flag + value.
    pub fn opt_f64(&mut self, x: Option<f64>) {
        self.u8(x.is_some() as u8);
        self.f64(x.unwrap_or(0.0));
    }
}

/// Reads little-endian fields, failing (never panicking) on truncated input.
pub struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    /// A reader over `buf`.
    pub fn new(buf: &'a [u8]) -> Self {
        Self { buf, pos: 0 }
    }
    /// The next `n` bytes.
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.pos.checked_add(n).filter(|e| *e <= self.buf.len());
        let end = end.ok_or_else(|| format!("FMU state truncated at byte {}", self.pos))?;
        let s = &self.buf[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn arr<const K: usize>(&mut self) -> Result<[u8; K], String> {
        let mut a = [0u8; K];
        a.copy_from_slice(self.take(K)?);
        Ok(a)
    }
    /// A u8.
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.arr::<1>()?[0])
    }
    /// A u16.
    pub fn u16(&mut self) -> Result<u16, String> {
        Ok(u16::from_le_bytes(self.arr()?))
    }
    /// A u32.
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.arr()?))
    }
    /// A u64.
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.arr()?))
    }
    /// An i32.
    pub fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.arr()?))
    }
    /// An f64.
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.arr()?))
    }
    /// u16-length-prefixed bytes.
    pub fn short_bytes(&mut self) -> Result<&'a [u8], String> {
        let n = self.u16()? as usize;
        self.take(n)
    }
    /// u32-length-prefixed bytes.
    pub fn bytes(&mut self) -> Result<&'a [u8], String> {
        let n = self.u32()? as usize;
        self.take(n)
    }
    /// Flag + f64.
    pub fn opt_f64(&mut self) -> Result<Option<f64>, String> {
        let flag = self.u8()?;
        let x = self.f64()?;
        match flag {
            0 => Ok(None),
            1 => Ok(Some(x)),
            f => Err(format!("bad option flag {f}")),
        }
    }
    /// A flag stored as u8 0 or 1 (anything else is refused).
    pub fn bool(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!(
                "flag byte {b} at {} (expected 0 or 1)",
                self.pos - 1
            )),
        }
    }
    /// `n` f64s.
    pub fn f64s<const N: usize>(&mut self) -> Result<[f64; N], String> {
        let mut a = [0.0; N];
        for x in a.iter_mut() {
            *x = self.f64()?;
        }
        Ok(a)
    }
    /// Bytes not yet read.
    pub fn remaining(&self) -> usize {
        self.buf.len() - self.pos
    }
}

/// Everything an FMU state holds, parsed.
#[derive(Debug, Clone, PartialEq)]
pub struct StateRecord {
    /// Model identifier.
    pub identifier: String,
    /// GUID (FMI 2.0) or instantiation token (FMI 3.0).
    pub id: String,
    /// Interface code (the instance's).
    pub interface: u8,
    /// Mode code (the instance's).
    pub mode: u8,
    /// Stale-value flags (the instance's).
    pub stale: u8,
    /// Time, s.
    pub time: f64,
    /// Start time, s.
    pub start_time: f64,
    /// Stop time, s.
    pub stop_time: Option<f64>,
    /// Tolerance.
    pub tolerance: Option<f64>,
    /// All values.
    pub values: Values,
    /// The model's own bytes ([`super::model::Model::save`]), if built.
    pub model: Option<Vec<u8>>,
}

/// The bytes of `r`.
pub fn encode(r: &StateRecord) -> Vec<u8> {
    let mut w = Writer::default();
    w.0.extend_from_slice(MAGIC);
    w.u32(FORMAT_VERSION);
    w.u64(0); // total length, patched below
    w.short_bytes(r.identifier.as_bytes());
    w.short_bytes(r.id.as_bytes());
    w.u8(r.interface);
    w.u8(r.mode);
    w.u8(r.stale);
    w.f64(r.time);
    w.f64(r.start_time);
    w.opt_f64(r.stop_time);
    w.opt_f64(r.tolerance);
    let v = &r.values;
    w.u32(v.reals.len() as u32);
    v.reals.iter().for_each(|x| w.f64(*x));
    w.u32(v.ints.len() as u32);
    v.ints.iter().for_each(|x| w.i32(*x));
    w.u32(v.flags.len() as u32);
    v.flags.iter().for_each(|x| w.u8(*x as u8));
    w.u32(v.strings.len() as u32);
    v.strings.iter().for_each(|x| w.bytes(x.as_bytes()));
    match &r.model {
        Some(m) => {
            w.u8(1);
            w.bytes(m);
        }
        None => {
            w.u8(0);
            w.bytes(&[]);
        }
    }
    let total = (w.0.len() + 8) as u64;
    w.0[12..20].copy_from_slice(&total.to_le_bytes());
    let sum = fnv1a64(&w.0, CHECKSUM_OFFSET);
    w.u64(sum);
    w.0
}

/// Parses `bytes` as a state of model `identifier` / `id` whose values have
/// the layout of `template` (magic, version, length, checksum, identity,
/// value counts, finite times, flags). The mode and the model bytes are
/// checked by the caller.
pub fn decode(
    bytes: &[u8],
    identifier: &str,
    id: &str,
    template: &Values,
) -> Result<StateRecord, String> {
    if bytes.len() < 28 {
        return Err(format!("FMU state of {} bytes is too short", bytes.len()));
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    let mut r = Reader::new(body);
    if r.take(8)? != MAGIC {
        return Err("not an FMU state of this library (bad magic)".into());
    }
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "FMU state format version {version}, expected {FORMAT_VERSION}"
        ));
    }
    let total = r.u64()?;
    if total != bytes.len() as u64 {
        return Err(format!(
            "FMU state length {} does not match its header ({total})",
            bytes.len()
        ));
    }
    let expected = fnv1a64(body, CHECKSUM_OFFSET);
    let mut s = [0u8; 8];
    s.copy_from_slice(sum);
    if u64::from_le_bytes(s) != expected {
        return Err("FMU state checksum mismatch (corrupted)".into());
    }
    let got_id = r.short_bytes()?;
    let got_token = r.short_bytes()?;
    if got_id != identifier.as_bytes() || got_token != id.as_bytes() {
        return Err(format!(
            "FMU state belongs to model {:?} {:?}, not {identifier} {id}",
            String::from_utf8_lossy(got_id),
            String::from_utf8_lossy(got_token),
        ));
    }
    let interface = r.u8()?;
    let mode = r.u8()?;
    let stale = r.u8()?;
    let time = r.f64()?;
    let start_time = r.f64()?;
    let stop_time = r.opt_f64()?;
    let tolerance = r.opt_f64()?;
    if !(time.is_finite() && start_time.is_finite())
        || stop_time.is_some_and(|t| !t.is_finite())
        || tolerance.is_some_and(|t| !(t.is_finite() && t > 0.0))
    {
        return Err("non-finite time, stop time or tolerance in FMU state".into());
    }
    let mut values = template.clone();
    let count = |r: &mut Reader, want: usize, what: &str| -> Result<(), String> {
        let n = r.u32()? as usize;
        if n == want {
            Ok(())
        } else {
            Err(format!(
                "FMU state has {n} {what} values, the model has {want}"
            ))
        }
    };
    count(&mut r, values.reals.len(), "Float64")?;
    for x in values.reals.iter_mut() {
        *x = r.f64()?;
    }
    count(&mut r, values.ints.len(), "Int32")?;
    for x in values.ints.iter_mut() {
        *x = r.i32()?;
    }
    count(&mut r, values.flags.len(), "Boolean")?;
    for x in values.flags.iter_mut() {
        *x = match r.u8()? {
            0 => false,
            1 => true,
            b => return Err(format!("Boolean value {b} in FMU state")),
        };
    }
    count(&mut r, values.strings.len(), "String")?;
    for x in values.strings.iter_mut() {
        *x = CString::new(r.bytes()?).map_err(|_| "NUL inside a string in FMU state")?;
    }
    let has_model = r.u8()?;
    let model_bytes = r.bytes()?;
    if r.remaining() != 0 {
        return Err("trailing bytes in FMU state".into());
    }
    let model = match has_model {
        0 if model_bytes.is_empty() => None,
        1 => Some(model_bytes.to_vec()),
        f => return Err(format!("bad model flag {f}")),
    };
    Ok(StateRecord {
        identifier: identifier.to_string(),
        id: id.to_string(),
        interface,
        mode,
        stale,
        time,
        start_time,
        stop_time,
        tolerance,
        values,
        model,
    })
}
