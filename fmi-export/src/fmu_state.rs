//! FMU state: what `fmi2GetFMUstate` keeps and `fmi2SerializeFMUstate`
//! writes.
//!
//! Models save their state with [`StateWriter::put`], any value whose type
//! derives `serde::Serialize` (encoded compactly and bit-exactly with
//! `postcard`: an `f64` is its eight bytes, so NaN payloads and signed
//! zeros survive), and read it back with [`StateReader::get`] in the same
//! order. No field is ever written by position.
//!
//! The bytes are sealed in a checked envelope (all integers little-endian):
//!
//! | bytes       | content                                              |
//! |-------------|------------------------------------------------------|
//! | 8           | magic `RSFMI2ST`                                     |
//! | 4           | envelope format version (u32, currently 2)           |
//! | 4 + n       | GUID of the FMU (u32 length, UTF-8)                  |
//! | 4 + n       | state layout of the model (u32 length, UTF-8)        |
//! | 8           | payload length (u64)                                 |
//! | payload     | layer data + model bytes                             |
//! | 8           | FNV-1a 64 of every byte before it                    |
//!
//! The layout string names the model's version and its
//! [`CoSimModel::STATE_LAYOUT`](crate::CoSimModel::STATE_LAYOUT): a state
//! saved by an older build, whose structs may differ, is refused with a
//! message saying so instead of being misread.
//!
//! The payload, in postcard: the layer's time (`f64`), state-machine state
//! (`u8`) and whether a value was set since the last computation (`bool`);
//! the store (its Real, Integer, Boolean and String values, each a
//! sequence indexed by value reference, then the experiment: start time,
//! optional stop time, optional tolerance); the model's bytes (u64 length,
//! then what [`CoSimModel::save_state`](crate::CoSimModel::save_state)
//! wrote).
//!
//! The checksum catches accidents only, so the reader stands on its own
//! against forged bytes: nothing is allocated from a length in the bytes
//! (a sequence grows with the elements actually decoded), and everything a
//! [`StateReader`] decodes is charged against its budget (elements of
//! sequences, strings); a length beyond the data or the budget is refused
//! with a message.

use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::budget::{Budget, Budgeted};
use crate::hash::fnv1a_64;
use crate::model::ModelError;

pub const MAGIC: &[u8; 8] = b"RSFMI2ST";
pub const FORMAT_VERSION: u32 = 2;

/// Collects the state of a model for
/// [`CoSimModel::save_state`](crate::CoSimModel::save_state).
#[derive(Default, Debug, Clone)]
pub struct StateWriter {
    buf: Vec<u8>,
}

impl StateWriter {
    pub fn new() -> Self {
        Self::default()
    }
    /// Appends `v`.
    pub fn put<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), ModelError> {
        let buf = std::mem::take(&mut self.buf);
        self.buf = postcard::to_extend(v, buf)
            .map_err(|e| ModelError::new(format!("cannot save the FMU state: {e}")))?;
        Ok(())
    }
    /// Appends a length-prefixed block of bytes.
    pub fn put_bytes(&mut self, v: &[u8]) {
        self.buf.extend_from_slice(&(v.len() as u64).to_le_bytes());
        self.buf.extend_from_slice(v);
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
/// panics) on truncated or malformed data, and never allocates more than
/// its budget.
#[derive(Debug, Clone)]
pub struct StateReader<'a> {
    buf: &'a [u8],
    pos: usize,
    /// Heap bytes decoding may still take.
    budget: usize,
}

impl<'a> StateReader<'a> {
    /// A reader of `buf` with a budget as large as the data could ever
    /// need: a state this build wrote itself.
    pub fn new(buf: &'a [u8]) -> Self {
        Self::with_budget(buf, usize::MAX)
    }
    /// A reader of `buf` whose decoded values may take `budget` bytes of
    /// heap in all (what their sequences hold and their strings).
    pub fn with_budget(buf: &'a [u8], budget: usize) -> Self {
        StateReader {
            buf,
            pos: 0,
            budget,
        }
    }
    /// The heap bytes decoding may still take.
    pub fn budget(&self) -> usize {
        self.budget
    }
    /// The next value, of the type that was put there.
    pub fn get<T: DeserializeOwned>(&mut self) -> Result<T, ModelError> {
        let rest = &self.buf[self.pos..];
        let budget = Budget::new(self.budget);
        let mut de = postcard::Deserializer::from_bytes(rest);
        let decoded = T::deserialize(Budgeted {
            inner: &mut de,
            budget: &budget,
        })
        .and_then(|v| de.finalize().map(|left| (v, left.len())));
        let (v, left) = decoded.map_err(|e| match budget.refused() {
            Some(n) => ModelError::new(format!(
                "state data at offset {} needs more memory than a state of this FMU can hold: {n} more bytes with {} of its budget of {} left",
                self.pos,
                budget.left(),
                self.budget
            )),
            None => ModelError::new(format!("state data malformed at offset {}: {e}", self.pos)),
        })?;
        self.pos += rest.len() - left;
        self.budget = budget.left();
        Ok(v)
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
    fn u32(&mut self) -> Result<u32, ModelError> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self) -> Result<u64, ModelError> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    /// A block written by [`StateWriter::put_bytes`].
    pub fn get_bytes(&mut self) -> Result<&'a [u8], ModelError> {
        let n = self.u64()?;
        let left = (self.buf.len() - self.pos) as u64;
        if n > left {
            return Err(ModelError::new(format!(
                "state data truncated: length {n} exceeds the {left} bytes left"
            )));
        }
        self.take(n as usize)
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

fn put_str(out: &mut Vec<u8>, s: &str) {
    out.extend_from_slice(&(s.len() as u32).to_le_bytes());
    out.extend_from_slice(s.as_bytes());
}

/// Wraps `payload` in the envelope.
pub(crate) fn seal(guid: &str, layout: &str, payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(payload.len() + guid.len() + layout.len() + 40);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    put_str(&mut out, guid);
    put_str(&mut out, layout);
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    let sum = fnv1a_64(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// Checks the envelope and returns the payload; the error says what is wrong.
pub(crate) fn open<'a>(guid: &str, layout: &str, bytes: &'a [u8]) -> Result<&'a [u8], String> {
    let n = bytes.len();
    let trunc = || format!("serialized state is truncated ({n} bytes)");
    if n < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
        if n < MAGIC.len() && MAGIC.starts_with(bytes) {
            return Err(trunc());
        }
        return Err("bytes are not a serialized state of this FMU (bad magic)".to_owned());
    }
    let mut r = StateReader::new(&bytes[MAGIC.len()..]);
    let version = r.u32().map_err(|_| trunc())?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized state has format version {version}, an {} layout; this FMU reads version {FORMAT_VERSION}",
            if version < FORMAT_VERSION { "older" } else { "unknown" }
        ));
    }
    let text = |r: &mut StateReader<'a>| -> Result<&'a [u8], String> {
        let len = r.u32().map_err(|_| trunc())? as usize;
        r.take(len).map_err(|_| trunc())
    };
    let g = text(&mut r)?;
    if g != guid.as_bytes() {
        return Err(format!(
            "serialized state belongs to a different FMU (GUID {}, expected {guid})",
            String::from_utf8_lossy(g)
        ));
    }
    let l = text(&mut r)?;
    if l != layout.as_bytes() {
        return Err(format!(
            "serialized state was saved with state layout {}, this FMU has {layout}: the saved data cannot be read",
            String::from_utf8_lossy(l)
        ));
    }
    let plen = r.u64().map_err(|_| trunc())?;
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
    use serde::Deserialize;

    #[derive(Serialize, Deserialize, Debug, PartialEq)]
    struct Sample {
        x: f64,
        v: Vec<f64>,
        on: Option<bool>,
        name: String,
    }

    #[test]
    fn writer_reader_round_trip_is_bit_exact() {
        let mut w = StateWriter::new();
        let s = Sample {
            x: -0.0,
            v: vec![f64::from_bits(0x7ff8_0000_0000_1234), 1.5],
            on: Some(true),
            name: "héllo".into(),
        };
        w.put(&s).unwrap();
        w.put(&u64::MAX).unwrap();
        w.put_bytes(&[1, 2, 3]);
        let b = w.into_bytes();
        let mut r = StateReader::new(&b);
        let back: Sample = r.get().unwrap();
        assert_eq!(back.x.to_bits(), (-0.0f64).to_bits());
        assert_eq!(back.v[0].to_bits(), 0x7ff8_0000_0000_1234);
        assert_eq!((back.on, back.name.as_str()), (Some(true), "héllo"));
        assert_eq!(r.get::<u64>().unwrap(), u64::MAX);
        assert_eq!(r.get_bytes().unwrap(), &[1, 2, 3]);
        r.finish().unwrap();
        assert!(r.get::<u8>().unwrap_err().message.contains("malformed"));
    }

    #[test]
    fn reader_refuses_huge_lengths_without_allocating() {
        let mut w = StateWriter::new();
        w.put_bytes(&[]);
        let mut b = w.into_bytes();
        b[..8].copy_from_slice(&(u64::MAX / 2).to_le_bytes());
        assert!(StateReader::new(&b)
            .get_bytes()
            .unwrap_err()
            .message
            .contains("exceeds"));
        // A vector length far beyond the data.
        let mut w = StateWriter::new();
        w.put(&u64::MAX).unwrap();
        let b = w.into_bytes();
        assert!(StateReader::new(&b).get::<Vec<f64>>().is_err());
    }

    #[test]
    fn reader_charges_what_it_decodes_to_its_budget() {
        let mut w = StateWriter::new();
        w.put(&vec![1.0f64; 100]).unwrap();
        w.put(&"abcdef".to_owned()).unwrap();
        let b = w.into_bytes();
        // 100 f64 and 6 string bytes: 806 bytes of heap.
        let mut r = StateReader::with_budget(&b, 806);
        assert_eq!(r.get::<Vec<f64>>().unwrap().len(), 100);
        assert_eq!(r.budget(), 6);
        assert_eq!(r.get::<String>().unwrap(), "abcdef");
        assert_eq!(r.budget(), 0);
        let e = StateReader::with_budget(&b, 799)
            .get::<Vec<f64>>()
            .unwrap_err()
            .message;
        assert!(
            e.contains("needs more memory") && e.contains("budget of 799"),
            "{e}"
        );
        // Fixed-size parts (arrays, structs, options) are not charged.
        let mut w = StateWriter::new();
        w.put(&([1.0f64; 12], Some(2u8))).unwrap();
        let b = w.into_bytes();
        let mut r = StateReader::with_budget(&b, 0);
        assert_eq!(r.get::<([f64; 12], Option<u8>)>().unwrap().1, Some(2));
    }

    #[test]
    fn reader_reserves_nothing_from_a_forged_length() {
        let mut w = StateWriter::new();
        w.put(&(1u64 << 40)).unwrap();
        w.put(&[0u8; 16]).unwrap();
        let b = w.into_bytes();
        // Vec<u64> of 2^40 elements from 16 bytes: refused as truncated,
        // after at most the two elements the data holds.
        let e = StateReader::with_budget(&b, 1 << 20)
            .get::<Vec<u64>>()
            .unwrap_err()
            .message;
        assert!(e.contains("malformed"), "{e}");
        // Elements whose encoding is empty (but that take memory) would fill
        // the heap from those 16 bytes: the budget stops them.
        #[derive(serde::Deserialize, Debug)]
        struct Empty {
            #[serde(skip)]
            _pad: [u64; 4],
        }
        let e = StateReader::with_budget(&b, 4096)
            .get::<Vec<Empty>>()
            .unwrap_err()
            .message;
        assert!(e.contains("budget of 4096"), "{e}");
    }

    #[test]
    fn envelope_checks() {
        let (g, l) = ("{guid}", "1.0/1");
        let sealed = seal(g, l, b"payload");
        assert_eq!(open(g, l, &sealed).unwrap(), b"payload");
        assert!(open("{other}", l, &sealed)
            .unwrap_err()
            .contains("different FMU"));
        let e = open(g, "1.1/2", &sealed).unwrap_err();
        assert!(
            e.contains("state layout 1.0/1") && e.contains("1.1/2"),
            "{e}"
        );
        assert!(open(g, l, b"garbage garbage garbage")
            .unwrap_err()
            .contains("bad magic"));
        assert!(open(g, l, b"RSF").unwrap_err().contains("truncated"));
        assert!(open(g, l, &sealed[..sealed.len() - 3])
            .unwrap_err()
            .contains("truncated"));
        assert!(open(g, l, &sealed[..14]).unwrap_err().contains("truncated"));
        let mut extra = sealed.clone();
        extra.push(0);
        assert!(open(g, l, &extra).unwrap_err().contains("trailing"));
        let mut bad = sealed.clone();
        let i = bad.len() - 10;
        bad[i] ^= 1;
        assert!(open(g, l, &bad).unwrap_err().contains("checksum"));
        let mut v1 = sealed.clone();
        v1[8] = 1;
        let e = open(g, l, &v1).unwrap_err();
        assert!(e.contains("format version 1") && e.contains("older"), "{e}");
    }
}
