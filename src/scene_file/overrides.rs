//! `--set KEY=VALUE`: a key of the file replaced or added before the file is read.

use crate::{input, Error, Result};

/// Sets `KEY=VALUE` in the file's table `root`: the key's parts separated by dots (a
/// number picks an entry of an array of tables: `walls.0.layers`), the value as TOML
/// (`30`, `true`, `"edac"`, `[0.0, 1.0]`), or else a bare word as a string
/// (`fluid.method=edac`).
pub fn apply(root: &mut toml::Value, set: &str) -> Result<()> {
    let Some((key, raw)) = set.split_once('=') else {
        return input(format!(
            "--set takes KEY=VALUE (as `--set fluid.c0=30`), got `{set}`"
        ));
    };
    let key = key.trim();
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return input(format!("--set {set}: the key `{key}` has an empty part"));
    }
    let mut value = Some(parse_value(raw.trim()));
    let mut here = root;
    for (i, part) in parts.iter().enumerate() {
        let last = i + 1 == parts.len();
        let parent = parts[..i].join(".");
        here = match here {
            toml::Value::Table(t) => {
                if last {
                    t.insert(part.to_string(), value.take().expect("set once"));
                    return Ok(());
                }
                t.entry(part.to_string())
                    .or_insert_with(|| toml::Value::Table(toml::Table::new()))
            }
            toml::Value::Array(a) => {
                let len = a.len();
                let n: usize = part.parse().map_err(|_| {
                    Error::Input(format!(
                        "--set {set}: `{parent}` is a list, so `{part}` must be an index from 0 to {}",
                        len.saturating_sub(1)
                    ))
                })?;
                let Some(entry) = a.get_mut(n) else {
                    return input(format!(
                        "--set {set}: `{parent}` has {len} entries, so no entry {n}"
                    ));
                };
                if last {
                    *entry = value.take().expect("set once");
                    return Ok(());
                }
                entry
            }
            _ => {
                return input(format!(
                    "--set {set}: `{parent}` is a value, not a table with keys"
                ))
            }
        };
    }
    Ok(())
}

/// A value as TOML reads it, or else the text itself as a string.
fn parse_value(raw: &str) -> toml::Value {
    toml::from_str::<toml::Table>(&format!("v = {raw}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(raw.to_string()))
}
