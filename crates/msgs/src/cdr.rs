//! ROS 2 plain CDR (XCDR1), the payload of every ROS 2 message on DDS, Zenoh and in bags.
//!
//! # Wire format
//!
//! From the OMG DDS-XTypes 1.3 spec, §7.4.1 (plain CDR, `PLAIN_CDR` encapsulation) and
//! §7.6.2.1 (encapsulation header), as ROS 2's Fast-CDR based typesupport and PyPI
//! `rosbags` (`rosbags/serde/cdr.py`) use it:
//! - a 4-byte encapsulation header: `00 01` little endian (`CDR_LE`) or `00 00` big endian
//!   (`CDR_BE`), then two option bytes (`00 00` when written; ignored when read);
//! - primitives in the header's byte order, each aligned to its own size (1, 2, 4 or 8:
//!   XCDR1 aligns 8-byte types to 8) counted from the first byte after the header, padding
//!   bytes zero;
//! - `bool` one byte 0/1; `string` a `uint32` length counting the terminating NUL, the
//!   UTF-8 bytes, then the NUL;
//! - a sequence `T[]` a `uint32` element count, then the elements; a fixed array `T[N]`
//!   the N elements only; a structure its fields in order, with no padding of its own.
//!
//! Decoding is bounded: every length is checked against the bytes left before anything is
//! allocated, so a malformed payload is a [`CdrError`], never a panic or a huge allocation.

use thiserror::Error;

/// The encapsulation header this crate writes: CDR little endian, options 0.
pub const CDR_LE_HEADER: [u8; 4] = [0x00, 0x01, 0x00, 0x00];

/// A payload that cannot be decoded.
#[derive(Debug, Error, PartialEq, Eq)]
#[non_exhaustive]
pub enum CdrError {
    /// Fewer bytes than the 4-byte encapsulation header.
    #[error("CDR payload of {len} bytes is shorter than its 4-byte header")]
    NoHeader {
        /// Payload length.
        len: usize,
    },
    /// An encapsulation other than plain CDR (XCDR2, parameter lists...).
    #[error("unsupported CDR encapsulation {kind:#06x} (expected 0x0000 CDR_BE or 0x0001 CDR_LE)")]
    Encapsulation {
        /// The two representation-identifier bytes, big endian.
        kind: u16,
    },
    /// The payload ends inside a value.
    #[error("CDR payload ends at byte {len}: {needed} more bytes needed at offset {offset}")]
    Truncated {
        /// Offset (after the header) of the value being read.
        offset: usize,
        /// Bytes that value needs.
        needed: usize,
        /// Payload length after the header.
        len: usize,
    },
    /// A sequence or string length that cannot fit in what is left.
    #[error("CDR length {count} at offset {offset} exceeds the {left} bytes left")]
    Length {
        /// Offset of the length field.
        offset: usize,
        /// The length read.
        count: u64,
        /// Bytes left after it.
        left: usize,
    },
    /// A string without its NUL terminator or not valid UTF-8.
    #[error("CDR string at offset {offset}: {problem}")]
    String {
        /// Offset of the string's length field.
        offset: usize,
        /// What is wrong with it.
        problem: &'static str,
    },
    /// A `bool` byte other than 0 or 1.
    #[error("CDR bool at offset {offset} is {value}, not 0 or 1")]
    Bool {
        /// Offset of the byte.
        offset: usize,
        /// The byte.
        value: u8,
    },
    /// Bytes left over after the message (more than the 3 bytes of final padding allowed).
    #[error("{extra} bytes left after the message")]
    Trailing {
        /// Bytes left.
        extra: usize,
    },
}

/// Writes one CDR payload (little endian, header included).
#[derive(Debug)]
pub struct CdrWriter {
    buf: Vec<u8>,
}

impl Default for CdrWriter {
    fn default() -> Self {
        Self::new()
    }
}

impl CdrWriter {
    /// A writer holding only the `CDR_LE` header.
    pub fn new() -> Self {
        Self::with_capacity(64)
    }

    /// As [`CdrWriter::new`], reserving `bytes` for the body.
    pub fn with_capacity(bytes: usize) -> Self {
        let mut buf = Vec::with_capacity(bytes + 4);
        buf.extend_from_slice(&CDR_LE_HEADER);
        Self { buf }
    }

    /// Pads with zeros so the next byte is aligned to `align` (counted after the header).
    pub fn align(&mut self, align: usize) {
        let pos = self.buf.len() - 4;
        let pad = (align - pos % align) % align;
        self.buf.resize(self.buf.len() + pad, 0);
    }

    /// Appends raw bytes with no alignment (the body of a byte sequence or string).
    pub fn bytes(&mut self, data: &[u8]) {
        self.buf.extend_from_slice(data);
    }

    /// Appends a `uint32` length (a sequence count or string length).
    pub fn length(&mut self, len: usize) {
        // ROS 2 bounds every sequence by u32; a longer one is a broken invariant.
        let n = u32::try_from(len).expect("CDR sequence longer than u32::MAX");
        n.encode(self);
    }

    /// The finished payload.
    pub fn finish(self) -> Vec<u8> {
        self.buf
    }
}

/// Reads one CDR payload.
#[derive(Debug)]
pub struct CdrReader<'a> {
    body: &'a [u8],
    pos: usize,
    little: bool,
}

impl<'a> CdrReader<'a> {
    /// A reader over `payload`, checking its encapsulation header.
    pub fn new(payload: &'a [u8]) -> Result<Self, CdrError> {
        if payload.len() < 4 {
            return Err(CdrError::NoHeader { len: payload.len() });
        }
        let little = match (payload[0], payload[1]) {
            (0, 1) => true,
            (0, 0) => false,
            (a, b) => {
                return Err(CdrError::Encapsulation {
                    kind: u16::from_be_bytes([a, b]),
                })
            }
        };
        Ok(Self {
            body: &payload[4..],
            pos: 0,
            little,
        })
    }

    /// True when the payload is little endian.
    pub fn is_little_endian(&self) -> bool {
        self.little
    }

    /// Bytes left to read.
    pub fn remaining(&self) -> usize {
        self.body.len() - self.pos
    }

    /// Skips padding up to the next multiple of `align`.
    pub fn align(&mut self, align: usize) -> Result<(), CdrError> {
        let pad = (align - self.pos % align) % align;
        self.take(pad).map(|_| ())
    }

    /// The next `n` bytes, unaligned.
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], CdrError> {
        if n > self.remaining() {
            return Err(CdrError::Truncated {
                offset: self.pos,
                needed: n,
                len: self.body.len(),
            });
        }
        let out = &self.body[self.pos..self.pos + n];
        self.pos += n;
        Ok(out)
    }

    /// The next `N` bytes after aligning to `N`, in native order for `from_le/be_bytes`.
    fn primitive<const N: usize>(&mut self) -> Result<[u8; N], CdrError> {
        self.align(N)?;
        let mut out = [0u8; N];
        out.copy_from_slice(self.take(N)?);
        Ok(out)
    }

    /// A `uint32` count of elements each at least `min_size` bytes long, checked against
    /// the bytes left (so no allocation is ever larger than the payload).
    pub fn length(&mut self, min_size: usize) -> Result<usize, CdrError> {
        let offset = self.pos;
        let count = u32::decode(self)? as usize;
        let need = count.checked_mul(min_size.max(1));
        match need {
            Some(n) if n <= self.remaining() => Ok(count),
            _ => Err(CdrError::Length {
                offset,
                count: count as u64,
                left: self.remaining(),
            }),
        }
    }

    /// Checks that the whole payload was read (up to 3 bytes of final padding allowed,
    /// which some DDS writers add to reach a multiple of 4).
    pub fn finish(self) -> Result<(), CdrError> {
        match self.remaining() {
            0..=3 => Ok(()),
            extra => Err(CdrError::Trailing { extra }),
        }
    }
}

/// A value with a CDR encoding: primitives, strings, sequences, arrays and messages.
pub trait Cdr: Sized {
    /// The fewest bytes one encoded value takes (bounds sequence lengths when decoding).
    const MIN_SIZE: usize;

    /// Appends the value.
    fn encode(&self, w: &mut CdrWriter);

    /// Reads one value.
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, CdrError>;

    /// Appends `items` one after the other (bytes override it with one copy).
    fn encode_slice(items: &[Self], w: &mut CdrWriter) {
        items.iter().for_each(|x| x.encode(w));
    }

    /// Reads `n` values (bytes override it with one copy).
    fn decode_vec(r: &mut CdrReader<'_>, n: usize) -> Result<Vec<Self>, CdrError> {
        (0..n).map(|_| Self::decode(r)).collect()
    }
}

macro_rules! cdr_number {
    ($($t:ty),*) => {$(
        impl Cdr for $t {
            const MIN_SIZE: usize = std::mem::size_of::<$t>();
            fn encode(&self, w: &mut CdrWriter) {
                w.align(std::mem::size_of::<$t>());
                w.bytes(&self.to_le_bytes());
            }
            fn decode(r: &mut CdrReader<'_>) -> Result<Self, CdrError> {
                let b = r.primitive()?;
                Ok(if r.little { <$t>::from_le_bytes(b) } else { <$t>::from_be_bytes(b) })
            }
        }
    )*};
}
cdr_number!(i16, u16, i32, u32, i64, u64, f32, f64);

macro_rules! cdr_byte {
    ($($t:ty),*) => {$(
        impl Cdr for $t {
            const MIN_SIZE: usize = 1;
            fn encode(&self, w: &mut CdrWriter) {
                w.bytes(&self.to_le_bytes());
            }
            fn decode(r: &mut CdrReader<'_>) -> Result<Self, CdrError> {
                Ok(<$t>::from_le_bytes([r.take(1)?[0]]))
            }
            fn encode_slice(items: &[Self], w: &mut CdrWriter) {
                w.buf.extend(items.iter().map(|x| x.to_le_bytes()[0]));
            }
            fn decode_vec(r: &mut CdrReader<'_>, n: usize) -> Result<Vec<Self>, CdrError> {
                Ok(r.take(n)?.iter().map(|&b| <$t>::from_le_bytes([b])).collect())
            }
        }
    )*};
}
cdr_byte!(u8, i8);

impl Cdr for bool {
    const MIN_SIZE: usize = 1;
    fn encode(&self, w: &mut CdrWriter) {
        w.bytes(&[u8::from(*self)]);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, CdrError> {
        let offset = r.pos;
        match r.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            value => Err(CdrError::Bool { offset, value }),
        }
    }
}

impl Cdr for String {
    const MIN_SIZE: usize = 4;
    fn encode(&self, w: &mut CdrWriter) {
        w.length(self.len() + 1);
        w.bytes(self.as_bytes());
        w.bytes(&[0]);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, CdrError> {
        r.align(4)?;
        let offset = r.pos;
        let len = r.length(1)?;
        // A length of 0 (no NUL) is how some writers send an empty string.
        if len == 0 {
            return Ok(String::new());
        }
        let raw = r.take(len)?;
        let (text, nul) = raw.split_at(len - 1);
        if nul != [0] {
            return Err(CdrError::String {
                offset,
                problem: "no NUL terminator",
            });
        }
        String::from_utf8(text.to_vec()).map_err(|_| CdrError::String {
            offset,
            problem: "not UTF-8",
        })
    }
}

impl<T: Cdr> Cdr for Vec<T> {
    const MIN_SIZE: usize = 4;
    fn encode(&self, w: &mut CdrWriter) {
        w.length(self.len());
        T::encode_slice(self, w);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, CdrError> {
        let n = r.length(T::MIN_SIZE)?;
        T::decode_vec(r, n)
    }
}

impl<T: Cdr + Copy + Default, const N: usize> Cdr for [T; N] {
    const MIN_SIZE: usize = N * T::MIN_SIZE;
    fn encode(&self, w: &mut CdrWriter) {
        T::encode_slice(self, w);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, CdrError> {
        let mut out = [T::default(); N];
        for x in &mut out {
            *x = T::decode(r)?;
        }
        Ok(out)
    }
}

/// Encodes `value` as one CDR payload (header included).
pub fn to_cdr<T: Cdr>(value: &T) -> Vec<u8> {
    let mut w = CdrWriter::new();
    value.encode(&mut w);
    w.finish()
}

/// Decodes one CDR payload (header included) as a `T`, requiring all of it to be used.
pub fn from_cdr<T: Cdr>(payload: &[u8]) -> Result<T, CdrError> {
    let mut r = CdrReader::new(payload)?;
    let value = T::decode(&mut r)?;
    r.finish()?;
    Ok(value)
}

#[cfg(test)]
mod tests;
