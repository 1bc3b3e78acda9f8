//! LZF decompression (liblzf's format), for PCD `DATA binary_compressed`.

/// Decompresses `input` into exactly `out_len` bytes; `None` on corrupt input.
pub(crate) fn decompress(input: &[u8], out_len: usize) -> Option<Vec<u8>> {
    // A back reference of at most 264 bytes costs 2 or 3 input bytes, so the output is
    // at most ~132 times the input: a bound for a lying header.
    let mut out = Vec::with_capacity(out_len.min(input.len().saturating_mul(133)));
    let mut i = 0;
    while i < input.len() {
        let ctrl = input[i] as usize;
        i += 1;
        if ctrl < 32 {
            // Literal run of ctrl + 1 bytes.
            let run = input.get(i..i + ctrl + 1)?;
            out.extend_from_slice(run);
            i += ctrl + 1;
        } else {
            // Back reference: length in the top 3 bits (7 = extended), offset in the rest.
            let mut len = ctrl >> 5;
            if len == 7 {
                len += *input.get(i)? as usize;
                i += 1;
            }
            let back = ((ctrl & 0x1f) << 8) + *input.get(i)? as usize + 1;
            i += 1;
            let start = out.len().checked_sub(back)?;
            // Overlapping copies are allowed, so copy byte by byte.
            for k in 0..len + 2 {
                let b = out[start + k];
                out.push(b);
            }
        }
        if out.len() > out_len {
            return None;
        }
    }
    (out.len() == out_len).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_and_overlapping_back_reference() {
        // "abc" as a literal run, then a back reference of length 6 at distance 3:
        // ctrl = (6 - 2) << 5 | (offset - 1) >> 8, then (offset - 1) & 0xff.
        let input = [2, b'a', b'b', b'c', 4 << 5, 2];
        assert_eq!(decompress(&input, 9).unwrap(), b"abcabcabc");
        assert_eq!(decompress(&input, 8), None, "wrong declared length");
        assert_eq!(
            decompress(&[0x20, 5], 3),
            None,
            "reference before the start"
        );
    }
}
