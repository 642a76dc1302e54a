//! The repository is self-contained: no tracked file cites a background document
//! that is not in the repository, and every reference to a section of one of our
//! own docs (`docs/youbot.md §"Process data"`) names a heading that exists.
//!
//! Facts about hardware and other libraries live in `docs/` (youbot.md, oracles.md,
//! ethercat.md, field-reports.md) with their primary public sources; code cites those
//! sections, or states the fact where it is used.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Names of background documents that must never be cited. Built with `concat!` so
/// that this file does not match itself.
const FORBIDDEN: &[&str] = &[
    concat!("FAC", "TS"),
    concat!("ORAC", "LES"),
    concat!("ETHER", "CAT.md"),
    concat!("FIELD", "-REPORTS"),
    concat!("SEMAN", "TICS.md"),
    concat!("DES", "IGN.md"),
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The files git knows of or would add (`git ls-files --cached --others
/// --exclude-standard`), or every file under the root except `target/` and `.git/`
/// where git is not available.
fn files() -> Vec<PathBuf> {
    let root = root();
    let listed = Command::new("git")
        .arg("-C")
        .arg(&root)
        .args([
            "ls-files",
            "-z",
            "--cached",
            "--others",
            "--exclude-standard",
        ])
        .output()
        .ok()
        .filter(|o| o.status.success());
    match listed {
        Some(out) => out
            .stdout
            .split(|&b| b == 0)
            .filter(|p| !p.is_empty())
            .map(|p| PathBuf::from(String::from_utf8_lossy(p).into_owned()))
            .collect(),
        None => {
            let mut found = Vec::new();
            walk(&root, &root, &mut found);
            found
        }
    }
}

fn walk(root: &Path, dir: &Path, found: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name();
        if path.is_dir() {
            if name != "target" && name != ".git" {
                walk(root, &path, found);
            }
        } else if let Ok(rel) = path.strip_prefix(root) {
            found.push(rel.to_path_buf());
        }
    }
}

/// The text files among `files()`, with their contents (binary files are skipped,
/// and the fuzz corpora: the fuzzer's mutations of files that are checked here).
fn texts() -> Vec<(PathBuf, String)> {
    let root = root();
    files()
        .into_iter()
        .filter(|rel| !rel.starts_with("fuzz/corpus") && !rel.starts_with("fuzz/regressions"))
        .filter_map(|rel| {
            let text = std::fs::read_to_string(root.join(&rel)).ok()?;
            Some((rel, text))
        })
        .collect()
}

#[test]
fn no_file_cites_a_background_document() {
    let mut hits = Vec::new();
    for (path, text) in texts() {
        for (n, line) in text.lines().enumerate() {
            for name in FORBIDDEN {
                if line.contains(name) {
                    hits.push(format!(
                        "{}:{}: cites {name}: {}",
                        path.display(),
                        n + 1,
                        line.trim()
                    ));
                }
            }
        }
    }
    assert!(
        hits.is_empty(),
        "state the fact here or cite a section of docs/ instead:\n{}",
        hits.join("\n")
    );
}

/// The headings of a Markdown file, outside code fences, without their `#`s.
fn headings(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut fenced = false;
    for line in text.lines() {
        let t = line.trim_start();
        if t.starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if !fenced && t.starts_with('#') {
            let h = t.trim_start_matches('#');
            if h.starts_with(' ') {
                out.push(h.trim().to_string());
            }
        }
    }
    out
}

/// GitHub's anchor for a heading: lower case, punctuation dropped, spaces as `-`.
fn slug(heading: &str) -> String {
    heading
        .chars()
        .filter_map(|c| {
            if c.is_alphanumeric() || c == '-' || c == '_' {
                Some(c.to_lowercase().collect::<String>())
            } else if c == ' ' {
                Some("-".to_string())
            } else {
                None
            }
        })
        .collect()
}

fn is_path_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '/' | '.' | '_' | '-')
}

/// The `docs/….md` path that ends right before byte `end` of `line` (skipping one
/// space), if any.
fn doc_before(line: &str, end: usize) -> Option<&str> {
    let head = line[..end].strip_suffix(' ')?;
    let start = head
        .char_indices()
        .rev()
        .take_while(|&(_, c)| is_path_char(c))
        .last()
        .map(|(i, _)| i)?;
    let token = &head[start..];
    let token = token.get(token.find("docs/")?..)?;
    token.ends_with(".md").then_some(token)
}

/// Every `docs/x.md` mentioned in `line`, with the byte offset just past it.
fn doc_paths(line: &str) -> Vec<(&str, usize)> {
    let mut out = Vec::new();
    let mut from = 0;
    while let Some(i) = line[from..].find("docs/") {
        let at = from + i;
        let tail = &line[at..];
        let len = tail.find(|c: char| !is_path_char(c)).unwrap_or(tail.len());
        let token = &tail[..len];
        let preceded = line[..at].chars().next_back().is_some_and(is_path_char);
        if !preceded && token.ends_with(".md") {
            out.push((token, at + len));
        }
        from = at + len.max(1);
    }
    out
}

#[test]
fn every_doc_reference_names_an_existing_heading() {
    let texts = texts();
    let docs: BTreeMap<String, Vec<String>> = texts
        .iter()
        .filter(|(p, _)| p.starts_with("docs") && p.extension().is_some_and(|e| e == "md"))
        .map(|(p, t)| (p.to_string_lossy().replace('\\', "/"), headings(t)))
        .collect();
    assert!(
        docs.contains_key("docs/youbot.md"),
        "docs/youbot.md is tracked"
    );

    let mut bad = Vec::new();
    let mut checked = 0;
    for (path, text) in &texts {
        let here = path.to_string_lossy().replace('\\', "/");
        if path == Path::new("tests/self_contained.rs") {
            continue;
        }
        for (n, line) in text.lines().enumerate() {
            let at = format!("{here}:{}", n + 1);
            // Every docs/x.md mentioned exists.
            for (doc, end) in doc_paths(line) {
                if !docs.contains_key(doc) && !root().join(doc).exists() {
                    bad.push(format!("{at}: {doc} does not exist"));
                }
                // docs/x.md#anchor
                if let Some(anchor) = line[end..].strip_prefix('#') {
                    let anchor: String = anchor
                        .chars()
                        .take_while(|c| c.is_alphanumeric() || *c == '-' || *c == '_')
                        .collect();
                    checked += 1;
                    let ok = docs
                        .get(doc)
                        .is_some_and(|hs| hs.iter().any(|h| slug(h) == anchor));
                    if !ok {
                        bad.push(format!("{at}: {doc} has no heading for #{anchor}"));
                    }
                }
            }
            // docs/x.md §"Heading" (or §"Heading" inside a doc, for the same doc).
            for (i, _) in line.match_indices('§') {
                let after = &line[i + '§'.len_utf8()..];
                let after = after.strip_prefix('\\').unwrap_or(after);
                let Some(quoted) = after.strip_prefix('"') else {
                    continue;
                };
                let Some(close) = quoted.find('"') else {
                    bad.push(format!("{at}: a §\"…\" reference must close on its line"));
                    continue;
                };
                let heading = quoted[..close].trim_end_matches('\\');
                let target = match doc_before(line, i) {
                    Some(doc) => doc.to_string(),
                    None if docs.contains_key(&here) => here.clone(),
                    None => {
                        bad.push(format!(
                            "{at}: §\"{heading}\" names no document (write docs/x.md §\"{heading}\")"
                        ));
                        continue;
                    }
                };
                checked += 1;
                match docs.get(&target) {
                    Some(hs) if hs.iter().any(|h| h == heading) => {}
                    Some(_) => bad.push(format!("{at}: {target} has no heading \"{heading}\"")),
                    None => bad.push(format!("{at}: {target} is not a tracked doc")),
                }
            }
        }
    }
    assert!(bad.is_empty(), "broken doc references:\n{}", bad.join("\n"));
    assert!(checked > 50, "the references were found ({checked})");
}
