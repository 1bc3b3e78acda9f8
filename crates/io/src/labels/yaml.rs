//! The subset of YAML that ultralytics' `data.yaml` files use, so reading them needs
//! no YAML crate: top-level `key: value` pairs whose value is a scalar (plain, `'...'`
//! or `"..."`), a flow list `[a, 'b c']`, a block list (`- a` lines) or a block mapping
//! of index to name (`0: a` lines); nested mappings (roboflow's `roboflow:` block) are
//! skipped; `#` starts a comment outside quotes. Anything else is an error naming the
//! line.

use std::path::Path;

use crate::{IoError, Result};

/// A top-level value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A scalar, unquoted.
    Scalar(String),
    /// A list (flow, block, or a mapping `0: a, 1: b` in index order).
    List(Vec<String>),
    /// A nested block this subset does not read.
    Skipped,
}

/// Parses `text` (from `path`, for errors) into its top-level pairs, in order.
pub fn parse(path: &Path, text: &str) -> Result<Vec<(String, Value)>> {
    let mut out: Vec<(String, Value)> = Vec::new();
    let lines: Vec<&str> = text.lines().collect();
    let mut i = 0;
    while i < lines.len() {
        let line = strip_comment(lines[i]);
        i += 1;
        if line.trim().is_empty() || line.trim() == "---" {
            continue;
        }
        if line.starts_with(' ') || line.starts_with('\t') {
            return Err(IoError::parse(path, i, "indented line outside a block"));
        }
        let Some((key, rest)) = split_key(line) else {
            return Err(IoError::parse(
                path,
                i,
                format!("expected `key: value`, got {:?}", line.trim()),
            ));
        };
        let rest = rest.trim();
        if !rest.is_empty() {
            let value = if rest.starts_with('[') {
                Value::List(flow_list(rest).map_err(|m| IoError::parse(path, i, m))?)
            } else {
                Value::Scalar(unquote(rest))
            };
            out.push((key, value));
            continue;
        }
        // A block: the following indented (or `- `) lines.
        let mut items: Vec<String> = Vec::new();
        let mut indexed: Vec<(usize, String)> = Vec::new();
        let mut nested = false;
        while i < lines.len() {
            let l = strip_comment(lines[i]);
            if l.trim().is_empty() {
                i += 1;
                continue;
            }
            let indented = l.starts_with(' ') || l.starts_with('\t');
            let t = l.trim();
            if !indented && !t.starts_with("- ") && t != "-" {
                break;
            }
            i += 1;
            if let Some(item) = t.strip_prefix('-') {
                items.push(unquote(item.trim()));
            } else if let Some((k, v)) = split_key(t) {
                match k.parse::<usize>() {
                    Ok(n) => indexed.push((n, unquote(v.trim()))),
                    Err(_) => nested = true,
                }
            } else {
                return Err(IoError::parse(
                    path,
                    i,
                    format!("cannot read {t:?} in the block of {key:?}"),
                ));
            }
        }
        indexed.sort_by_key(|(n, _)| *n);
        for (k, (n, _)) in indexed.iter().enumerate() {
            if *n != k {
                return Err(IoError::invalid(
                    path,
                    format!("{key}: indices must be 0, 1, 2, ... (missing {k})"),
                ));
            }
        }
        let value = if nested {
            Value::Skipped
        } else if !indexed.is_empty() {
            Value::List(indexed.into_iter().map(|(_, v)| v).collect())
        } else {
            Value::List(items)
        };
        out.push((key, value));
    }
    Ok(out)
}

/// `key: rest`, with the key unquoted; `None` when the line has no `: ` outside quotes.
fn split_key(line: &str) -> Option<(String, &str)> {
    let mut quote = None;
    for (i, ch) in line.char_indices() {
        match (quote, ch) {
            (None, '\'' | '"') => quote = Some(ch),
            (Some(q), c) if c == q => quote = None,
            (None, ':') if line[i + 1..].is_empty() || line[i + 1..].starts_with([' ', '\t']) => {
                return Some((unquote(line[..i].trim()), &line[i + 1..]));
            }
            _ => {}
        }
    }
    None
}

fn strip_comment(line: &str) -> &str {
    let mut quote = None;
    for (i, ch) in line.char_indices() {
        match (quote, ch) {
            (None, '\'' | '"') => quote = Some(ch),
            (Some(q), c) if c == q => quote = None,
            (None, '#') if i == 0 || line[..i].ends_with([' ', '\t']) => return &line[..i],
            _ => {}
        }
    }
    line
}

fn unquote(s: &str) -> String {
    let s = s.trim();
    if s.len() >= 2
        && ((s.starts_with('\'') && s.ends_with('\'')) || (s.starts_with('"') && s.ends_with('"')))
    {
        let inner = &s[1..s.len() - 1];
        if s.starts_with('\'') {
            inner.replace("''", "'")
        } else {
            inner.replace("\\\"", "\"").replace("\\\\", "\\")
        }
    } else {
        s.to_string()
    }
}

/// `[a, 'b, c', "d"]` to its items.
fn flow_list(s: &str) -> std::result::Result<Vec<String>, String> {
    let inner = s
        .strip_prefix('[')
        .and_then(|r| r.strip_suffix(']'))
        .ok_or_else(|| format!("unterminated list {s:?}"))?;
    let mut items = Vec::new();
    let (mut start, mut quote) = (0, None);
    for (i, ch) in inner.char_indices() {
        match (quote, ch) {
            (None, '\'' | '"') => quote = Some(ch),
            (Some(q), c) if c == q => quote = None,
            (None, ',') => {
                items.push(unquote(&inner[start..i]));
                start = i + 1;
            }
            _ => {}
        }
    }
    if quote.is_some() {
        return Err(format!("unterminated quote in {s:?}"));
    }
    let last = inner[start..].trim();
    if !last.is_empty() {
        items.push(unquote(last));
    }
    Ok(items)
}

/// Quotes `s` for a flow list when needed.
pub fn quote(s: &str) -> String {
    format!("'{}'", s.replace('\'', "''"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_ultralytics_and_roboflow_forms() {
        let text = "train: ../train/images  # comment\nval: 'a b/images'\nnc: 3\nnames: ['Adjustable spanner', \"it's\", c]\nroboflow:\n  workspace: x\n  version: 4\n";
        let kv = parse(Path::new("d.yaml"), text).unwrap();
        assert_eq!(
            kv[0],
            ("train".into(), Value::Scalar("../train/images".into()))
        );
        assert_eq!(kv[1].1, Value::Scalar("a b/images".into()));
        assert_eq!(
            kv[3].1,
            Value::List(vec!["Adjustable spanner".into(), "it's".into(), "c".into()])
        );
        assert_eq!(kv[4].1, Value::Skipped);
        let mapping = parse(Path::new("d.yaml"), "names:\n  1: b\n  0: a\n").unwrap();
        assert_eq!(mapping[0].1, Value::List(vec!["a".into(), "b".into()]));
        let block = parse(Path::new("d.yaml"), "names:\n- a\n- 'b # c'\n").unwrap();
        assert_eq!(block[0].1, Value::List(vec!["a".into(), "b # c".into()]));
        let err = parse(Path::new("d.yaml"), "nc: 3\nnames [a]\n").unwrap_err();
        assert!(err.to_string().starts_with("d.yaml:2:"), "{err}");
        assert!(parse(Path::new("d.yaml"), "names:\n  0: a\n  2: c\n").is_err());
    }
}
