//! Saved FMU states (`fmi2GetFMUstate` & co., FMI 2.0.4 §2.1.8) and their
//! serialized bytes.
//!
//! A saved state is a [`Snapshot`]: a clone of the model plus the layer's
//! [`Run`]. Its bytes are pointer-free and self-checking, so bytes written by
//! another process (of the same binary) restore exactly, and anything else is
//! refused with a message instead of being trusted:
//!
//! ```text
//! magic "FMI2RSST" | format u32 | total length u64 | modelIdentifier | guid
//! | state u8 | stop time | discarded-at time | model bytes | CRC-32 (IEEE)
//! ```
//!
//! Integers and floats are little-endian; strings and the model bytes are
//! length-prefixed (u64); optional times are a flag byte and an f64. The CRC-32
//! (`crc32fast`, IEEE 802.3 polynomial) covers every byte before it.

use super::guid::static_guid;
use super::instance::Run;
use super::model::{Fmi2Model, ModelError};
use super::state::State;

const MAGIC: &[u8; 8] = b"FMI2RSST";
/// Bumped whenever the layout above changes.
const FORMAT_VERSION: u32 = 1;
/// magic + format + total length.
const HEADER_LEN: usize = 8 + 4 + 8;
const CRC_LEN: usize = 4;

/// A saved FMU state: everything that affects future outputs.
#[derive(Clone, Debug)]
pub struct Snapshot<M> {
    pub run: Run,
    pub model: M,
}

/// Appends little-endian values to a byte vector; for [`Fmi2Model::serialize`].
pub struct Encoder<'a> {
    out: &'a mut Vec<u8>,
}

impl<'a> Encoder<'a> {
    pub fn new(out: &'a mut Vec<u8>) -> Self {
        Encoder { out }
    }
    pub fn u8(&mut self, x: u8) {
        self.out.push(x);
    }
    pub fn bool(&mut self, x: bool) {
        self.u8(u8::from(x));
    }
    pub fn u32(&mut self, x: u32) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }
    pub fn u64(&mut self, x: u64) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }
    /// Bit-exact (`to_bits`), so NaN payloads and signed zeros survive.
    pub fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }
    /// An optional value: a flag byte, then the value (0 when absent).
    pub fn opt_f64(&mut self, x: Option<f64>) {
        self.bool(x.is_some());
        self.f64(x.unwrap_or(0.0));
    }
    /// A length-prefixed run of floats.
    pub fn f64s(&mut self, xs: &[f64]) {
        self.u64(xs.len() as u64);
        xs.iter().for_each(|&x| self.f64(x));
    }
    /// Length-prefixed bytes.
    pub fn bytes(&mut self, bytes: &[u8]) {
        self.u64(bytes.len() as u64);
        self.out.extend_from_slice(bytes);
    }
}

/// Reads what an [`Encoder`] wrote; every read is bounds-checked and a
/// short or malformed input is an error, never a panic.
pub struct Decoder<'a> {
    bytes: &'a [u8],
    offset: usize,
}

impl<'a> Decoder<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Decoder { bytes, offset: 0 }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], ModelError> {
        let rest = &self.bytes[self.offset..];
        if n > rest.len() {
            return Err(ModelError::new(format!(
                "serialized FMU state truncated: {n} bytes needed at offset {} of {}",
                self.offset,
                self.bytes.len()
            )));
        }
        self.offset += n;
        Ok(&rest[..n])
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], ModelError> {
        let mut out = [0; N];
        out.copy_from_slice(self.take(N)?);
        Ok(out)
    }
    pub fn u8(&mut self) -> Result<u8, ModelError> {
        Ok(self.array::<1>()?[0])
    }
    pub fn bool(&mut self) -> Result<bool, ModelError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            other => Err(ModelError::new(format!(
                "serialized FMU state malformed: boolean byte {other} at offset {}",
                self.offset - 1
            ))),
        }
    }
    pub fn u32(&mut self) -> Result<u32, ModelError> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    pub fn u64(&mut self) -> Result<u64, ModelError> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    pub fn f64(&mut self) -> Result<f64, ModelError> {
        Ok(f64::from_bits(self.u64()?))
    }
    pub fn opt_f64(&mut self) -> Result<Option<f64>, ModelError> {
        let present = self.bool()?;
        let x = self.f64()?;
        Ok(present.then_some(x))
    }
    /// Reads a length; refuses one longer than the remaining bytes (so a
    /// corrupted length cannot trigger a huge allocation).
    fn len(&mut self, element_size: usize) -> Result<usize, ModelError> {
        let len = self.u64()?;
        let remaining = (self.bytes.len() - self.offset) / element_size;
        usize::try_from(len)
            .ok()
            .filter(|&n| n <= remaining)
            .ok_or_else(|| {
                ModelError::new(format!(
                    "serialized FMU state malformed: length {len} exceeds the {remaining} remaining elements"
                ))
            })
    }
    pub fn f64s(&mut self) -> Result<Vec<f64>, ModelError> {
        let n = self.len(8)?;
        (0..n).map(|_| self.f64()).collect()
    }
    pub fn bytes(&mut self) -> Result<&'a [u8], ModelError> {
        let n = self.len(1)?;
        self.take(n)
    }
    /// Succeeds only if every byte was read.
    pub fn finish(self) -> Result<(), ModelError> {
        let left = self.bytes.len() - self.offset;
        if left == 0 {
            Ok(())
        } else {
            Err(ModelError::new(format!(
                "serialized FMU state malformed: {left} unread bytes at the end"
            )))
        }
    }
}

/// The serialized bytes of `snapshot`.
pub fn serialize<M: Fmi2Model>(snapshot: &Snapshot<M>) -> Vec<u8> {
    let info = M::info();
    let mut model_bytes = Vec::new();
    snapshot.model.serialize(&mut model_bytes);
    let mut out = Vec::with_capacity(HEADER_LEN + model_bytes.len() + 128);
    let mut e = Encoder::new(&mut out);
    e.out.extend_from_slice(MAGIC);
    e.u32(FORMAT_VERSION);
    e.u64(0); // total length, patched below
    e.bytes(info.model_identifier.as_bytes());
    e.bytes(static_guid(info).as_bytes());
    e.u8(snapshot.run.state.to_byte());
    e.opt_f64(snapshot.run.stop_time);
    e.opt_f64(snapshot.run.discarded_at);
    e.bytes(&model_bytes);
    let total = (out.len() + CRC_LEN) as u64;
    out[12..HEADER_LEN].copy_from_slice(&total.to_le_bytes());
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

/// The snapshot `bytes` encode, if they are intact and were written by this
/// FMU (same model identifier and GUID).
pub fn deserialize<M: Fmi2Model>(bytes: &[u8]) -> Result<Snapshot<M>, ModelError> {
    let info = M::info();
    let size = bytes.len();
    if size < HEADER_LEN + CRC_LEN || &bytes[..8] != MAGIC {
        return Err(ModelError::new(format!(
            "not a serialized FMU state of this layer ({size} bytes, magic missing)"
        )));
    }
    let (body, crc) = bytes.split_at(size - CRC_LEN);
    let mut d = Decoder::new(&body[8..]);
    let version = d.u32()?;
    if version != FORMAT_VERSION {
        return Err(ModelError::new(format!(
            "serialized FMU state has format version {version}; this binary reads {FORMAT_VERSION}"
        )));
    }
    let total = d.u64()?;
    if total != size as u64 {
        return Err(ModelError::new(format!(
            "serialized FMU state is {size} bytes but says it is {total} (truncated or padded)"
        )));
    }
    let expected_crc = u32::from_le_bytes([crc[0], crc[1], crc[2], crc[3]]);
    let actual_crc = crc32fast::hash(body);
    if actual_crc != expected_crc {
        return Err(ModelError::new(format!(
            "serialized FMU state is corrupted: CRC-32 {actual_crc:08x}, expected {expected_crc:08x}"
        )));
    }
    let identifier = d.bytes()?;
    let their_guid = d.bytes()?;
    let our_guid = static_guid(info);
    if identifier != info.model_identifier.as_bytes() || their_guid != our_guid.as_bytes() {
        return Err(ModelError::new(format!(
            "serialized FMU state belongs to {} {}, not {} {our_guid}",
            String::from_utf8_lossy(identifier),
            String::from_utf8_lossy(their_guid),
            info.model_identifier
        )));
    }
    let state_byte = d.u8()?;
    let state = State::from_byte(state_byte).ok_or_else(|| {
        ModelError::new(format!(
            "serialized FMU state malformed: state byte {state_byte}"
        ))
    })?;
    let stop_time = d.opt_f64()?;
    let discarded_at = d.opt_f64()?;
    let model = M::deserialize(d.bytes()?)?;
    d.finish()?;
    Ok(Snapshot {
        run: Run {
            state,
            stop_time,
            discarded_at,
        },
        model,
    })
}
