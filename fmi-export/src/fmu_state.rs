//! FMU state: the model-facing [`StateWriter`]/[`StateReader`] (typed,
//! little-endian) and the checked binary envelope used by
//! `fmi2SerializeFMUstate` and, internally, by `fmi2GetFMUstate`.
//!
//! Envelope (all integers little-endian):
//!
//! | bytes       | content                                  |
//! |-------------|------------------------------------------|
//! | 8           | magic `RSFMI2ST`                         |
//! | 4           | format version (u32, currently 1)        |
//! | 4 + n       | GUID of the FMU (u32 length, UTF-8)      |
//! | 8           | payload length (u64)                     |
//! | payload     | layer data + model bytes                 |
//! | 8           | FNV-1a 64 of every byte before it        |

use crate::hash::fnv1a_64;
use crate::model::ModelError;

pub const MAGIC: &[u8; 8] = b"RSFMI2ST";
pub const FORMAT_VERSION: u32 = 1;

/// Writes typed values for [`CoSimModel::save_state`](crate::CoSimModel::save_state).
#[derive(Default, Debug, Clone)]
pub struct StateWriter {
    buf: Vec<u8>,
}

impl StateWriter {
    pub fn new() -> Self {
        Self::default()
    }
    pub fn put_u8(&mut self, v: u8) {
        self.buf.push(v);
    }
    pub fn put_bool(&mut self, v: bool) {
        self.buf.push(u8::from(v));
    }
    pub fn put_i32(&mut self, v: i32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn put_u32(&mut self, v: u32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn put_u64(&mut self, v: u64) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    pub fn put_i64(&mut self, v: i64) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }
    /// Bit-exact (NaN payloads and signed zeros survive).
    pub fn put_f64(&mut self, v: f64) {
        self.buf.extend_from_slice(&v.to_bits().to_le_bytes());
    }
    pub fn put_bytes(&mut self, v: &[u8]) {
        self.put_u64(v.len() as u64);
        self.buf.extend_from_slice(v);
    }
    pub fn put_str(&mut self, v: &str) {
        self.put_bytes(v.as_bytes());
    }
    pub fn put_f64s(&mut self, v: &[f64]) {
        self.put_u64(v.len() as u64);
        v.iter().for_each(|x| self.put_f64(*x));
    }
    pub fn len(&self) -> usize {
        self.buf.len()
    }
    pub fn is_empty(&self) -> bool {
        self.buf.is_empty()
    }
    pub fn into_bytes(self) -> Vec<u8> {
        self.buf
    }
}

/// Reads what a [`StateWriter`] wrote; every getter fails cleanly (never
/// panics) on truncated or malformed data.
#[derive(Debug, Clone)]
pub struct StateReader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> StateReader<'a> {
    pub fn new(buf: &'a [u8]) -> Self {
        StateReader { buf, pos: 0 }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], ModelError> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|&e| e <= self.buf.len())
            .ok_or_else(|| {
                ModelError::new(format!(
                    "state data truncated: needed {n} bytes at offset {}, {} left",
                    self.pos,
                    self.buf.len() - self.pos
                ))
            })?;
        let s = &self.buf[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], ModelError> {
        Ok(self.take(N)?.try_into().expect("length checked"))
    }
    pub fn get_u8(&mut self) -> Result<u8, ModelError> {
        Ok(self.take(1)?[0])
    }
    pub fn get_bool(&mut self) -> Result<bool, ModelError> {
        match self.get_u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(ModelError::new(format!(
                "state data malformed: {b} is not a Boolean"
            ))),
        }
    }
    pub fn get_i32(&mut self) -> Result<i32, ModelError> {
        Ok(i32::from_le_bytes(self.array()?))
    }
    pub fn get_u32(&mut self) -> Result<u32, ModelError> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    pub fn get_u64(&mut self) -> Result<u64, ModelError> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    pub fn get_i64(&mut self) -> Result<i64, ModelError> {
        Ok(i64::from_le_bytes(self.array()?))
    }
    pub fn get_f64(&mut self) -> Result<f64, ModelError> {
        Ok(f64::from_bits(self.get_u64()?))
    }
    fn get_len(&mut self, elem: usize) -> Result<usize, ModelError> {
        let n = self.get_u64()?;
        // Refuse lengths that cannot fit in what is left before allocating.
        let left = (self.buf.len() - self.pos) as u64;
        if n.checked_mul(elem as u64).is_none_or(|b| b > left) {
            return Err(ModelError::new(format!(
                "state data truncated: length {n} exceeds the {left} bytes left"
            )));
        }
        Ok(n as usize)
    }
    pub fn get_bytes(&mut self) -> Result<&'a [u8], ModelError> {
        let n = self.get_len(1)?;
        self.take(n)
    }
    pub fn get_string(&mut self) -> Result<String, ModelError> {
        let b = self.get_bytes()?;
        String::from_utf8(b.to_vec())
            .map_err(|_| ModelError::new("state data malformed: string is not UTF-8"))
    }
    pub fn get_f64s(&mut self) -> Result<Vec<f64>, ModelError> {
        let n = self.get_len(8)?;
        (0..n).map(|_| self.get_f64()).collect()
    }
    /// Bytes not read yet.
    pub fn remaining(&self) -> usize {
        self.buf.len() - self.pos
    }
    /// Fails unless everything was read.
    pub fn finish(&self) -> Result<(), ModelError> {
        if self.remaining() == 0 {
            Ok(())
        } else {
            Err(ModelError::new(format!(
                "state data malformed: {} unread bytes",
                self.remaining()
            )))
        }
    }
}

/// Wraps `payload` in the envelope.
pub(crate) fn seal(guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(payload.len() + guid.len() + 40);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    let sum = fnv1a_64(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// Checks the envelope and returns the payload; the error says what is wrong.
pub(crate) fn open<'a>(guid: &str, bytes: &'a [u8]) -> Result<&'a [u8], String> {
    let n = bytes.len();
    let trunc = || format!("serialized state is truncated ({n} bytes)");
    if n < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
        if n < MAGIC.len() && MAGIC.starts_with(bytes) {
            return Err(trunc());
        }
        return Err("bytes are not a serialized state of this FMU (bad magic)".to_owned());
    }
    let mut r = StateReader::new(&bytes[MAGIC.len()..]);
    let version = r.get_u32().map_err(|_| trunc())?;
    if version != FORMAT_VERSION {
        return Err(format!("serialized state has format version {version}, this FMU reads version {FORMAT_VERSION}"));
    }
    let glen = r.get_u32().map_err(|_| trunc())? as usize;
    let g = r.take(glen).map_err(|_| trunc())?;
    if g != guid.as_bytes() {
        return Err(format!(
            "serialized state belongs to a different FMU (GUID {}, expected {guid})",
            String::from_utf8_lossy(g)
        ));
    }
    let plen = r.get_u64().map_err(|_| trunc())?;
    let header = n - r.remaining();
    let expected_total = (header as u64)
        .checked_add(plen)
        .and_then(|t| t.checked_add(8));
    match expected_total {
        Some(t) if t == n as u64 => {}
        Some(t) if t > n as u64 => {
            return Err(format!(
                "serialized state is truncated ({n} bytes, header announces {t})"
            ))
        }
        Some(t) => {
            return Err(format!(
                "serialized state has {} trailing bytes",
                n as u64 - t
            ))
        }
        None => return Err(trunc()),
    }
    let body_end = n - 8;
    let stored = u64::from_le_bytes(bytes[body_end..].try_into().expect("8 bytes"));
    if stored != fnv1a_64(&bytes[..body_end]) {
        return Err("serialized state is corrupted (checksum mismatch)".to_owned());
    }
    Ok(&bytes[header..body_end])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writer_reader_round_trip() {
        let mut w = StateWriter::new();
        w.put_f64(-0.0);
        w.put_f64(f64::from_bits(0x7ff8_0000_0000_1234));
        w.put_u64(u64::MAX);
        w.put_i32(-7);
        w.put_bool(true);
        w.put_str("héllo");
        w.put_f64s(&[1.5, 2.5]);
        w.put_bytes(&[1, 2, 3]);
        let b = w.into_bytes();
        let mut r = StateReader::new(&b);
        assert_eq!(r.get_f64().unwrap().to_bits(), (-0.0f64).to_bits());
        assert_eq!(r.get_f64().unwrap().to_bits(), 0x7ff8_0000_0000_1234);
        assert_eq!(r.get_u64().unwrap(), u64::MAX);
        assert_eq!(r.get_i32().unwrap(), -7);
        assert!(r.get_bool().unwrap());
        assert_eq!(r.get_string().unwrap(), "héllo");
        assert_eq!(r.get_f64s().unwrap(), vec![1.5, 2.5]);
        assert_eq!(r.get_bytes().unwrap(), &[1, 2, 3]);
        r.finish().unwrap();
        assert!(r.get_u8().unwrap_err().message.contains("truncated"));
    }

    #[test]
    fn reader_refuses_huge_lengths_without_allocating() {
        let mut w = StateWriter::new();
        w.put_u64(u64::MAX / 2);
        let b = w.into_bytes();
        assert!(StateReader::new(&b)
            .get_f64s()
            .unwrap_err()
            .message
            .contains("exceeds"));
        assert!(StateReader::new(&[2])
            .get_bool()
            .unwrap_err()
            .message
            .contains("not a Boolean"));
    }

    #[test]
    fn envelope_checks() {
        let g = "{guid}";
        let sealed = seal(g, b"payload");
        assert_eq!(open(g, &sealed).unwrap(), b"payload");
        assert!(open("{other}", &sealed)
            .unwrap_err()
            .contains("different FMU"));
        assert!(open(g, b"garbage garbage garbage")
            .unwrap_err()
            .contains("bad magic"));
        assert!(open(g, b"RSF").unwrap_err().contains("truncated"));
        assert!(open(g, &sealed[..sealed.len() - 3])
            .unwrap_err()
            .contains("truncated"));
        assert!(open(g, &sealed[..14]).unwrap_err().contains("truncated"));
        let mut extra = sealed.clone();
        extra.push(0);
        assert!(open(g, &extra).unwrap_err().contains("trailing"));
        let mut bad = sealed.clone();
        let i = bad.len() - 10;
        bad[i] ^= 1;
        assert!(open(g, &bad).unwrap_err().contains("checksum"));
        let mut v2 = sealed.clone();
        v2[8] = 2;
        assert!(open(g, &v2).unwrap_err().contains("format version 2"));
    }
}
