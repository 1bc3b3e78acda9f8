//! Just enough of the ZIP format to take one member out of an archive held in memory:
//! the end-of-central-directory record, the central directory (which has the real sizes
//! even when the local header defers them to a data descriptor), stored and deflated
//! members. ZIP64 and encryption are refused. Integrity is the caller's sha256.

use std::io::Read;

const EOCD: u32 = 0x0605_4b50;
const CENTRAL: u32 = 0x0201_4b50;
const LOCAL: u32 = 0x0403_4b50;

fn u16_at(b: &[u8], at: usize) -> Option<u16> {
    Some(u16::from_le_bytes(b.get(at..at + 2)?.try_into().ok()?))
}

fn u32_at(b: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_le_bytes(b.get(at..at + 4)?.try_into().ok()?))
}

/// The bytes of member `name` of the zip archive `archive`, or why not.
pub(super) fn read_member(archive: &[u8], name: &str) -> Result<Vec<u8>, String> {
    let truncated = || "truncated or not a zip archive".to_string();
    // The EOCD record is 22 bytes plus a comment of at most 65535 bytes.
    let lowest = archive.len().saturating_sub(22 + 65535);
    let eocd = (lowest..archive.len().saturating_sub(21))
        .rev()
        .find(|&i| u32_at(archive, i) == Some(EOCD))
        .ok_or_else(|| "no end-of-central-directory record: not a zip archive".to_string())?;
    let entries = u16_at(archive, eocd + 10).ok_or_else(truncated)? as usize;
    let mut at = u32_at(archive, eocd + 16).ok_or_else(truncated)? as usize;
    if at == 0xFFFF_FFFF {
        return Err("ZIP64 archives are not supported".into());
    }
    let mut names = Vec::new();
    for _ in 0..entries {
        if u32_at(archive, at) != Some(CENTRAL) {
            return Err(truncated());
        }
        let field = |off: usize| u32_at(archive, at + off).ok_or_else(truncated);
        let short = |off: usize| {
            u16_at(archive, at + off)
                .map(usize::from)
                .ok_or_else(truncated)
        };
        let (flags, method) = (short(8)?, short(10)?);
        let (packed, size) = (field(20)? as usize, field(24)? as usize);
        let (name_len, extra_len, comment_len) = (short(28)?, short(30)?, short(32)?);
        let local = field(42)? as usize;
        let entry_name = archive
            .get(at + 46..at + 46 + name_len)
            .ok_or_else(truncated)?;
        let entry_name = String::from_utf8_lossy(entry_name).into_owned();
        at += 46 + name_len + extra_len + comment_len;
        if entry_name != name {
            names.push(entry_name);
            continue;
        }
        if flags & 1 != 0 {
            return Err(format!("{name} is encrypted"));
        }
        if u32_at(archive, local) != Some(LOCAL) {
            return Err(truncated());
        }
        let n = u16_at(archive, local + 26).ok_or_else(truncated)? as usize;
        let e = u16_at(archive, local + 28).ok_or_else(truncated)? as usize;
        let start = local + 30 + n + e;
        let data = archive.get(start..start + packed).ok_or_else(truncated)?;
        let out = match method {
            0 => data.to_vec(),
            8 => {
                let mut out = Vec::with_capacity(size);
                flate2::read::DeflateDecoder::new(data)
                    .read_to_end(&mut out)
                    .map_err(|e| format!("{name}: corrupt deflate data: {e}"))?;
                out
            }
            m => return Err(format!("{name}: compression method {m} is not supported")),
        };
        if out.len() != size {
            return Err(format!(
                "{name}: unpacked {} bytes, the directory says {size}",
                out.len()
            ));
        }
        return Ok(out);
    }
    Err(format!("no member {name:?} (members: {names:?})"))
}
