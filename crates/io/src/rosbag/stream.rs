//! Streams the messages of an MCAP file in file order with bounded memory: one record (or
//! one chunk being decompressed) at a time, through `mcap`'s sans-io `LinearReader`.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::Read;
use std::path::Path;

use mcap::records::Record;
use mcap::sans_io::linear_reader::{LinearReadEvent, LinearReader, LinearReaderOptions};

use crate::{IoError, Result};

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

/// Calls `visit(channel, log_time_ns, payload)` for every message of the MCAP file
/// `path`, in file order; stops at the first error `visit` returns.
pub fn for_each_message(
    path: &Path,
    mut visit: impl FnMut(&ChannelInfo, u64, &[u8]) -> Result<()>,
) -> Result<()> {
    let mut file = File::open(path).map_err(|e| IoError::os(path, e))?;
    let len = file.metadata().map_err(|e| IoError::os(path, e))?.len();
    // No record is longer than the file: a garbled length is an error, not a huge buffer.
    let limit = usize::try_from(len).unwrap_or(usize::MAX);
    let mut reader = LinearReader::new_with_options(
        LinearReaderOptions::default().with_record_length_limit(limit),
    );
    let mut schemas: BTreeMap<u16, String> = BTreeMap::new();
    let mut channels: BTreeMap<u16, ChannelInfo> = BTreeMap::new();
    let bad = |e: mcap::McapError| {
        match e {
        mcap::McapError::UnsupportedCompression(name) => IoError::invalid(
            path,
            format!("MCAP chunks are compressed with {name}; semcell reads uncompressed chunks only (rosbag2's `fastwrite` storage preset writes those): convert the bag first"),
        ),
        other => IoError::invalid(path, format!("not a valid MCAP file: {other}")),
    }
    };
    loop {
        let event = match reader.next_event() {
            None => return Ok(()),
            Some(event) => event.map_err(bad)?,
        };
        let (opcode, data) = match event {
            LinearReadEvent::Record { data, opcode } => (opcode, data),
            LinearReadEvent::ReadRequest(n) => {
                let buf = reader.insert(n);
                let read = file.read(buf).map_err(|e| IoError::os(path, e))?;
                reader.notify_read(read);
                if read == 0 && n > 0 {
                    return Err(IoError::invalid(
                        path,
                        "not a valid MCAP file: it ends inside a record",
                    ));
                }
                continue;
            }
        };
        match mcap::parse_record(opcode, data).map_err(bad)? {
            Record::Schema { header, .. } => {
                schemas.insert(header.id, header.name);
            }
            Record::Channel(c) => {
                let type_name = schemas.get(&c.schema_id).cloned().unwrap_or_default();
                let info = ChannelInfo {
                    topic: c.topic,
                    type_name,
                    encoding: c.message_encoding,
                };
                channels.insert(c.id, info);
            }
            Record::Message { header, data } => {
                let Some(channel) = channels.get(&header.channel_id) else {
                    return Err(IoError::invalid(
                        path,
                        format!(
                            "message on channel {} before its channel record",
                            header.channel_id
                        ),
                    ));
                };
                visit(channel, header.log_time, &data)?;
            }
            _ => {}
        }
    }
}
