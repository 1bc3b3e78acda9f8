//! Streams the messages of an MCAP file in file order with bounded memory: one record or
//! one chunk at a time, through `mcap`'s sans-io `LinearReader`.
//!
//! Chunks are taken whole and opened here (MCAP specification, "Chunk" record: the
//! records inside, concatenated, compressed with `compression`): uncompressed, or `zstd`
//! (what rosbag2's MCAP writer uses by default, libmcap's `McapWriterOptions`) decoded by
//! the pure-Rust `ruzstd`, up to [`MAX_CHUNK_BYTES`] uncompressed; `lz4` is refused by name.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::Read;
use std::path::Path;

use mcap::records::{op, Record};
use mcap::sans_io::linear_reader::{LinearReadEvent, LinearReader, LinearReaderOptions};

use crate::{IoError, Result};

/// Largest uncompressed chunk accepted (one chunk holds at least one message; a 4K 16-bit
/// depth image is 16 MiB).
pub const MAX_CHUNK_BYTES: u64 = 256 << 20;

/// One channel: its topic, schema (ROS type) name and message encoding.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChannelInfo {
    /// Topic, e.g. `/camera/color/image_raw`.
    pub topic: String,
    /// ROS type of the schema, e.g. `sensor_msgs/msg/Image` (empty without a schema).
    pub type_name: String,
    /// Message encoding (`cdr` for rosbag2).
    pub encoding: String,
}

/// Schemas and channels seen so far, and the caller's visitor.
struct State<'p, F> {
    path: &'p Path,
    schemas: BTreeMap<u16, String>,
    channels: BTreeMap<u16, ChannelInfo>,
    visit: F,
}

impl<F: FnMut(&ChannelInfo, u64, &[u8]) -> Result<()>> State<'_, F> {
    fn bad(&self, message: impl std::fmt::Display) -> IoError {
        IoError::invalid(self.path, format!("not a valid MCAP file: {message}"))
    }

    fn record(&mut self, opcode: u8, body: &[u8]) -> Result<()> {
        // Only the records this reader uses are parsed, and only once their length fields
        // fit in the record (the parser sizes buffers from them before reading).
        if ![op::SCHEMA, op::CHANNEL, op::MESSAGE, op::CHUNK].contains(&opcode) {
            return Ok(());
        }
        if !lengths_fit(opcode, body) {
            return Err(self.bad(format!(
                "record {opcode:#04x} has a length field past its end"
            )));
        }
        match mcap::parse_record(opcode, body).map_err(|e| self.bad(e))? {
            Record::Schema { header, .. } => {
                self.schemas.insert(header.id, header.name);
            }
            Record::Channel(c) => {
                let type_name = self.schemas.get(&c.schema_id).cloned().unwrap_or_default();
                let info = ChannelInfo {
                    topic: c.topic,
                    type_name,
                    encoding: c.message_encoding,
                };
                self.channels.insert(c.id, info);
            }
            Record::Message { header, data } => {
                let Some(channel) = self.channels.get(&header.channel_id) else {
                    return Err(self.bad(format!(
                        "message on channel {} before its channel record",
                        header.channel_id
                    )));
                };
                (self.visit)(channel, header.log_time, &data)?;
            }
            Record::Chunk { header, data } => {
                let size = header.uncompressed_size;
                if size > MAX_CHUNK_BYTES {
                    return Err(self.bad(format!(
                        "a chunk of {size} bytes (more than {MAX_CHUNK_BYTES})"
                    )));
                }
                let records = match header.compression.as_str() {
                    "" => data.into_owned(),
                    "zstd" => {
                        let mut out = Vec::new();
                        let decoder = ruzstd::decoding::StreamingDecoder::new(&data[..]).map_err(|e| self.bad(format!("zstd chunk: {e}")))?;
                        decoder.take(size).read_to_end(&mut out).map_err(|e| self.bad(format!("zstd chunk: {e}")))?;
                        out
                    }
                    other => {
                        return Err(IoError::invalid(
                            self.path,
                            format!("MCAP chunks are compressed with {other}; semcell reads uncompressed and zstd chunks"),
                        ))
                    }
                };
                if records.len() as u64 != size {
                    return Err(self.bad(format!(
                        "a chunk holds {} bytes, its header says {size}",
                        records.len()
                    )));
                }
                let mut rest = &records[..];
                while !rest.is_empty() {
                    let (opcode, len) = match rest {
                        [op, l @ ..] if l.len() >= 8 => (
                            *op,
                            u64::from_le_bytes(l[..8].try_into().unwrap_or_default()),
                        ),
                        _ => return Err(self.bad("a chunk ends inside a record header")),
                    };
                    let body = usize::try_from(len)
                        .ok()
                        .and_then(|n| rest.get(9..9usize.checked_add(n)?));
                    let Some(body) = body else {
                        return Err(self.bad("a record runs past the end of its chunk"));
                    };
                    self.record(opcode, body)?;
                    rest = &rest[9 + body.len()..];
                }
            }
            _ => {}
        }
        Ok(())
    }
}

/// One field of a record, for [`lengths_fit`].
#[derive(Clone, Copy)]
enum Field {
    /// So many fixed bytes.
    Fixed(usize),
    /// A `uint32` length then that many bytes (string, byte array).
    Prefixed32,
    /// A `uint32` byte length then string pairs, each a [`Field::Prefixed32`].
    Map,
    /// A `uint64` length then that many bytes.
    Prefixed64,
}

/// True when every length-prefixed field of a Schema, Channel, Message or Chunk record
/// (layouts from the MCAP specification) lies inside `body`.
fn lengths_fit(opcode: u8, body: &[u8]) -> bool {
    use Field::*;
    let fields: &[Field] = match opcode {
        op::SCHEMA => &[Fixed(2), Prefixed32, Prefixed32, Prefixed32],
        op::CHANNEL => &[Fixed(4), Prefixed32, Prefixed32, Map],
        op::MESSAGE => &[Fixed(22)],
        op::CHUNK => &[Fixed(28), Prefixed32, Prefixed64],
        _ => return true,
    };
    fn take(rest: &mut &[u8], n: u64) -> Option<()> {
        let n = usize::try_from(n).ok().filter(|&n| n <= rest.len())?;
        *rest = &rest[n..];
        Some(())
    }
    fn prefixed(rest: &mut &[u8], width: usize) -> Option<u64> {
        let raw = rest.get(..width)?;
        let n = if width == 4 {
            u32::from_le_bytes(raw.try_into().ok()?) as u64
        } else {
            u64::from_le_bytes(raw.try_into().ok()?)
        };
        *rest = &rest[width..];
        take(&mut { *rest }, n).map(|_| n)
    }
    let mut rest = body;
    fields.iter().all(|f| {
        let ok = match *f {
            Fixed(n) => take(&mut rest, n as u64),
            Prefixed32 => prefixed(&mut rest, 4).and_then(|n| take(&mut rest, n)),
            Prefixed64 => prefixed(&mut rest, 8).and_then(|n| take(&mut rest, n)),
            Map => prefixed(&mut rest, 4).and_then(|n| {
                let mut map = &rest[..n as usize];
                while !map.is_empty() {
                    prefixed(&mut map, 4).and_then(|k| take(&mut map, k))?;
                }
                take(&mut rest, n)
            }),
        };
        ok.is_some()
    })
}

/// Calls `visit(channel, log_time_ns, payload)` for every message of the MCAP file
/// `path`, in file order; stops at the first error `visit` returns.
pub fn for_each_message(
    path: &Path,
    visit: impl FnMut(&ChannelInfo, u64, &[u8]) -> Result<()>,
) -> Result<()> {
    let mut file = File::open(path).map_err(|e| IoError::os(path, e))?;
    let len = file.metadata().map_err(|e| IoError::os(path, e))?.len();
    // No record is longer than the file: a garbled length is an error, not a huge buffer.
    let limit = usize::try_from(len).unwrap_or(usize::MAX);
    let options = LinearReaderOptions::default()
        .with_record_length_limit(limit)
        .with_emit_chunks(true);
    let mut reader = LinearReader::new_with_options(options);
    let mut state = State {
        path,
        schemas: BTreeMap::new(),
        channels: BTreeMap::new(),
        visit,
    };
    loop {
        let event = match reader.next_event() {
            None => return Ok(()),
            Some(event) => event.map_err(|e| state.bad(e))?,
        };
        match event {
            LinearReadEvent::Record { data, opcode } => state.record(opcode, data)?,
            LinearReadEvent::ReadRequest(n) => {
                let buf = reader.insert(n);
                let read = file.read(buf).map_err(|e| IoError::os(path, e))?;
                reader.notify_read(read);
                if read == 0 && n > 0 {
                    return Err(state.bad("it ends inside a record"));
                }
            }
        }
    }
}
