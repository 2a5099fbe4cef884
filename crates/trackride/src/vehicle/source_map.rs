//! Maps a field path of a vehicle description back to its line in the TOML text.

use std::ops::Range;
use toml::de::{DeTable, DeValue};
use toml_edit::{Document, Item};

/// One step of a field path.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Segment {
    /// A table key.
    Key(&'static str),
    /// A 1-based element of an array (stations are numbered from 1, as in the thesis).
    Number(usize),
}

/// Renders a path as `stations[2].trailing_arm.theta0_rad`.
pub(crate) fn render(path: &[Segment]) -> String {
    let mut out = String::new();
    for seg in path {
        match seg {
            Segment::Key(k) => {
                if !out.is_empty() {
                    out.push('.');
                }
                out.push_str(k);
            }
            Segment::Number(n) => out.push_str(&format!("[{n}]")),
        }
    }
    out
}

/// Renders a path tracked while deserializing (`serde_path_to_error`, 0-based indices) in the
/// convention of [`render`]: `stations[2].trailing_arm` for the second station's arm.
pub(crate) fn render_tracked<'a>(path: impl IntoIterator<Item = &'a serde_path_to_error::Segment>) -> String {
    use serde_path_to_error::Segment as S;
    let mut out = String::new();
    for seg in path {
        match seg {
            S::Seq { index } => out.push_str(&format!("[{}]", index + 1)),
            S::Map { key: name } | S::Enum { variant: name } => push_key(&mut out, name),
            S::Unknown => push_key(&mut out, "?"),
        }
    }
    out
}

fn push_key(out: &mut String, key: &str) {
    if !out.is_empty() {
        out.push('.');
    }
    out.push_str(key);
}

/// Bare key put in place of a duplicate key to find the table it is in.
const PROBE: &str = "__trackride_duplicate_key__";

/// The key at `span` (where the parser reports a duplicate key) and, if it can be found, the
/// path of the table holding it (`stations[2].trailing_arm`, empty at the root). The key is
/// replaced by a probe key and the text parsed again (the parser recovers from other errors), so
/// dotted keys, inline tables, headers and arrays of tables resolve as TOML defines them.
pub(crate) fn duplicate_key_at(text: &str, span: Range<usize>) -> Option<(String, Option<String>)> {
    let raw = text.get(span.clone())?.trim();
    if raw.is_empty() {
        return None;
    }
    let key = raw.trim_matches(|c| c == '"' || c == '\'').to_string();
    let probed = format!("{}{PROBE}{}", &text[..span.start], &text[span.end..]);
    let (root, _) = DeTable::parse_recoverable(&probed);
    let mut path = String::new();
    let table = find_probe(root.get_ref(), &mut path).then_some(path);
    Some((key, table))
}

/// Depth-first search for [`PROBE`]; on success `path` is the path of its table.
fn find_probe(table: &DeTable<'_>, path: &mut String) -> bool {
    for (key, value) in table.iter() {
        if key.get_ref() == PROBE {
            return true;
        }
        let len = path.len();
        push_key(path, key.get_ref());
        if probe_in_value(value.get_ref(), path) {
            return true;
        }
        path.truncate(len);
    }
    false
}

fn probe_in_value(value: &DeValue<'_>, path: &mut String) -> bool {
    match value {
        DeValue::Table(t) => find_probe(t, path),
        DeValue::Array(items) => items.iter().enumerate().any(|(i, item)| {
            let len = path.len();
            path.push_str(&format!("[{}]", i + 1));
            let found = probe_in_value(item.get_ref(), path);
            if !found {
                path.truncate(len);
            }
            found
        }),
        _ => false,
    }
}

/// 1-based line number of a byte offset.
pub(crate) fn line_of_offset(text: &str, offset: usize) -> usize {
    let end = offset.min(text.len());
    text.as_bytes()[..end].iter().filter(|&&b| b == b'\n').count() + 1
}

/// Line of the deepest element of `path` present in `text` (the field itself, or the table that
/// should hold it when it is missing). `None` if the text does not parse or nothing has a span.
pub(crate) fn line_of_path(text: &str, path: &[Segment]) -> Option<usize> {
    let Ok(doc) = Document::parse(text) else {
        return line_of_key(text, path);
    };
    let mut item: &Item = doc.as_item();
    let mut best: Option<usize> = None;
    for seg in path {
        let next = match seg {
            Segment::Key(k) => item.get(*k),
            Segment::Number(n) => n.checked_sub(1).and_then(|i| item.get(i)),
        };
        match next {
            Some(found) => {
                if let Some(span) = found.span() {
                    best = Some(line_of_offset(text, span.start));
                }
                item = found;
            }
            None => break,
        }
    }
    best
}

/// Fallback when the span parser rejects a text the schema parser accepted (e.g. an integer
/// beyond i64): a textual walk that finds the n-th `[[key]]` header for each numbered segment and
/// then the first line assigning the last key after it.
fn line_of_key(text: &str, path: &[Segment]) -> Option<usize> {
    let mut from = 0;
    for (i, seg) in path.iter().enumerate() {
        match (seg, path.get(i + 1)) {
            (Segment::Key(k), Some(Segment::Number(n))) => {
                let header = format!("[[{k}]]");
                let mut at = from;
                for _ in 0..*n {
                    at += text[at..].find(&header)? + header.len();
                }
                from = at;
            }
            (Segment::Key(k), None) => {
                let start = line_of_offset(text, from) - 1;
                let found = text.lines().skip(start).position(|l| {
                    l.trim_start().strip_prefix(k).is_some_and(|rest| rest.trim_start().starts_with('='))
                })?;
                return Some(start + found + 1);
            }
            _ => {}
        }
    }
    None
}
