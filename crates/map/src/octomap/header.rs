//! The text header shared by `.bt` and `.ot` files (OctoMap
//! `AbstractOcTree::write` / `readHeader`): a magic first line, comment lines, then
//! `id`, `size`, `res` and `data` lines, followed by the binary node stream.

use std::path::Path;

use super::OctomapError;

/// First line of a `.bt` file (OctoMap `binaryFileHeader`).
pub const BT_MAGIC: &str = "# Octomap OcTree binary file";
/// First line of a `.ot` file (OctoMap `fileHeader`).
pub const OT_MAGIC: &str = "# Octomap OcTree file";

/// The parsed header.
#[derive(Debug, Clone, PartialEq)]
pub struct Header {
    /// Tree type (`OcTree`, `ColorOcTree`, ...).
    pub id: String,
    /// Number of nodes in the stream.
    pub size: usize,
    /// Leaf resolution, metres.
    pub resolution_m: f64,
}

/// Writes the header; `res` uses the shortest decimal that reads back to the same
/// `f64` (OctoMap writes 6 significant digits; both parse with `>>`).
pub fn write_header(out: &mut Vec<u8>, magic: &str, header: &Header) {
    let text = format!(
        "{magic}\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n\
         # written by semcell\nid {}\nsize {}\nres {}\ndata\n",
        header.id, header.size, header.resolution_m
    );
    out.extend_from_slice(text.as_bytes());
}

/// Parses the header at the start of `bytes`, which must begin with `magic`; returns
/// it and the offset of the node stream.
pub fn parse_header(
    bytes: &[u8],
    magic: &str,
    path: &Path,
) -> Result<(Header, usize), OctomapError> {
    let bad = |message: String| OctomapError::Header {
        path: path.to_path_buf(),
        message,
    };
    if !bytes.starts_with(magic.as_bytes()) {
        let first: String = String::from_utf8_lossy(&bytes[..bytes.len().min(40)])
            .lines()
            .next()
            .unwrap_or("")
            .to_string();
        return Err(bad(format!("first line is {first:?}, expected {magic:?}")));
    }
    let (mut id, mut size, mut res) = (None, None, None);
    let mut pos = 0;
    loop {
        let Some(nl) = bytes[pos..].iter().position(|&b| b == b'\n') else {
            return Err(bad("no `data` line before the end of the file".into()));
        };
        let line = String::from_utf8_lossy(&bytes[pos..pos + nl])
            .trim()
            .to_string();
        pos += nl + 1;
        let mut words = line.split_whitespace();
        match words.next() {
            None => {}
            Some(w) if w.starts_with('#') => {}
            Some("data") => break,
            Some(key @ ("id" | "size" | "res")) => {
                let value = words
                    .next()
                    .ok_or_else(|| bad(format!("`{key}` line without a value")))?;
                match key {
                    "id" => id = Some(value.to_string()),
                    "size" => {
                        size = Some(
                            value
                                .parse::<usize>()
                                .map_err(|_| bad(format!("size {value:?} is not a node count")))?,
                        )
                    }
                    _ => {
                        let r = value
                            .parse::<f64>()
                            .ok()
                            .filter(|r| r.is_finite() && *r > 0.0);
                        res = Some(r.ok_or_else(|| {
                            bad(format!("res {value:?} is not a positive resolution"))
                        })?)
                    }
                }
            }
            Some(other) => {
                tracing::warn!(path = %path.display(), "unknown header keyword {other:?}, skipped")
            }
        }
    }
    let header = Header {
        id: id.ok_or_else(|| bad("no `id` line".into()))?,
        size: size.ok_or_else(|| bad("no `size` line".into()))?,
        resolution_m: res.ok_or_else(|| bad("no `res` line".into()))?,
    };
    Ok((header, pos))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_roundtrip_and_errors() {
        let h = Header {
            id: "OcTree".into(),
            size: 42,
            resolution_m: 0.025,
        };
        let mut out = Vec::new();
        write_header(&mut out, BT_MAGIC, &h);
        out.extend_from_slice(&[1, 2, 3]);
        let (back, pos) = parse_header(&out, BT_MAGIC, Path::new("x.bt")).unwrap();
        assert_eq!(back, h);
        assert_eq!(&out[pos..], &[1, 2, 3]);
        let err = parse_header(&out, OT_MAGIC, Path::new("x.ot")).unwrap_err();
        assert!(err.to_string().contains("x.ot"), "{err}");
        let no_res = b"# Octomap OcTree binary file\nid OcTree\nsize 1\ndata\n";
        let err = parse_header(no_res, BT_MAGIC, Path::new("y.bt")).unwrap_err();
        assert!(err.to_string().contains("no `res` line"), "{err}");
    }
}
