//! Every measured figure the README and the docs quote is tied to the committed file a
//! documented command wrote it into, and must still say what that file says: a figure cannot
//! go stale.
//!
//! A quoted figure is marked by an HTML comment right after it, invisible when the Markdown
//! is rendered:
//!
//! ```text
//! 20<!-- fig docs/figures/walk/refit/summary.json steps_completed --> of 20 steps,
//! 17.132<!-- fig docs/figures/walk/refit/summary.json duration_s --> s,
//! 5.5<!-- fig docs/figures/walk/refit/summary.json steps/*/min_swing_clearance_m min ×1000 --> mm
//! 18<!-- fig docs/sweep/table.csv condition=nominal,controller=clf-qp,torque_bound=none completed --> of 20
//! ```
//!
//! The file is a JSON document (the value at a `/`-separated path; `*` takes every element
//! of an array, reduced by `min`, `max` or `sum`), a CSV table (the column of the row whose
//! named columns have the given values) or plain text (anything else: one or more quoted
//! anchors, each searched for after the one before, then the N-th number on the rest of the
//! last anchor's line):
//!
//! ```text
//! 119.5<!-- fig firmware/firmware.size "flash (" 2 --> KiB
//! 8.9e-13<!-- fig docs/figures/example_summary.txt "largest |u - u_Clarabel|" 1 -->
//! ```
//!
//! `×S` scales the value. The quoted number must equal the file's value rounded to as many
//! decimals as the quote shows; a quote in exponent form (`1.2e-3`) to as many significant
//! digits. Thousands separators in a quote (`17,151`) are ignored.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The Markdown files that quote figures: the README, each crate's README, docs/.
fn documents() -> Vec<PathBuf> {
    let root = root();
    let mut files = vec![root.join("README.md")];
    for dir in [root.clone(), root.join("docs")] {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() && path.join("README.md").is_file() {
                files.push(path.join("README.md"));
            } else if path.extension().is_some_and(|e| e == "md") && !files.contains(&path) {
                files.push(path);
            }
        }
    }
    files.sort();
    files.dedup();
    files
}

/// One marked figure: the number quoted and what it claims to be.
#[derive(Debug)]
struct Quote {
    document: PathBuf,
    line: usize,
    quoted: String,
    file: String,
    selector: Vec<String>,
}

fn quotes(document: &Path) -> Vec<Quote> {
    let text = std::fs::read_to_string(document).unwrap();
    let mut found = Vec::new();
    for (number, line) in text.lines().enumerate() {
        let mut rest = line;
        let mut before_len = 0;
        while let Some(start) = rest.find("<!-- fig ") {
            let before = &line[..before_len + start];
            let quoted: String = before
                .chars()
                .rev()
                .take_while(|c| c.is_ascii_digit() || ".,-−+e".contains(*c))
                .collect::<Vec<_>>()
                .into_iter()
                .rev()
                .collect();
            // What the scan took from the word before the number ("size 5" is not "e5").
            let quoted = quoted.trim_start_matches([',', 'e']).to_owned();
            let after = &rest[start + "<!-- fig ".len()..];
            let end = after.find("-->").unwrap_or(after.len());
            let mut words = selector_words(&after[..end]).into_iter();
            let file = words.next().unwrap_or_default();
            found.push(Quote {
                document: document.to_owned(),
                line: number + 1,
                quoted,
                file,
                selector: words.collect(),
            });
            let consumed = start + "<!-- fig ".len() + end;
            before_len += consumed;
            rest = &rest[consumed..];
        }
    }
    found
}

/// A marker's words: split at white space, except inside double quotes (a text anchor, kept
/// with its quotes so that it is not read as a JSON path).
fn selector_words(marker: &str) -> Vec<String> {
    let mut words = Vec::new();
    let mut rest = marker.trim_start();
    while !rest.is_empty() {
        let end = if let Some(quoted) = rest.strip_prefix('"') {
            quoted.find('"').map_or(rest.len(), |i| i + 2)
        } else {
            rest.find(char::is_whitespace).unwrap_or(rest.len())
        };
        words.push(rest[..end].to_owned());
        rest = rest[end..].trim_start();
    }
    words
}

/// The numbers on the rest of the line after the last anchor, each anchor searched for after
/// the one before it (a full stop after a number ends its sentence).
fn text_numbers(text: &str, anchors: &[&str]) -> Result<Vec<f64>, String> {
    let mut position = 0;
    for anchor in anchors {
        let found = text[position..]
            .find(anchor)
            .ok_or(format!("no \"{anchor}\" there"))?;
        position += found + anchor.len();
    }
    let line = text[position..].lines().next().unwrap_or("");
    Ok(line
        .split(|c: char| !(c.is_ascii_digit() || ".+-eE".contains(c)))
        .filter_map(|word| word.trim_end_matches('.').parse::<f64>().ok())
        .collect())
}

/// The value the quote names in its file.
fn value(quote: &Quote) -> Result<f64, String> {
    let path = root().join(&quote.file);
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", quote.file))?;
    let mut scale = 1.0;
    let mut reduce = None;
    let mut select = Vec::new();
    for word in &quote.selector {
        if let Some(s) = word.strip_prefix('×') {
            scale = s.parse::<f64>().map_err(|e| format!("scale {s}: {e}"))?;
        } else if ["min", "max", "sum"].contains(&word.as_str()) {
            reduce = Some(word.clone());
        } else {
            select.push(word.clone());
        }
    }
    let is_json = quote.file.ends_with(".json");
    let values: Vec<f64> = if !is_json && !quote.file.ends_with(".csv") {
        let anchors: Vec<&str> = select
            .iter()
            .filter_map(|w| w.strip_prefix('"').and_then(|w| w.strip_suffix('"')))
            .collect();
        let [index] = &select[anchors.len()..] else {
            return Err("a text figure needs `\"anchor\"… N`, anchors first".into());
        };
        let index: usize = index
            .parse()
            .ok()
            .filter(|i| *i > 0)
            .ok_or(format!("`{index}` is not a number's place (1, 2, …)"))?;
        if anchors.is_empty() {
            return Err("a text figure needs an anchor".into());
        }
        let numbers = text_numbers(&text, &anchors)?;
        let Some(v) = numbers.get(index - 1) else {
            return Err(format!("only {} numbers after the anchor", numbers.len()));
        };
        vec![*v]
    } else if quote.file.ends_with(".csv") {
        let [row, column] = &select[..] else {
            return Err("a CSV figure needs `col=value,… column`".into());
        };
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
        let col = |name: &str| header.iter().position(|h| *h == name);
        let wanted: Vec<(usize, &str)> = row
            .split(',')
            .map(|pair| {
                let (k, v) = pair.split_once('=').unwrap_or((pair, ""));
                (col(k).unwrap_or(usize::MAX), v)
            })
            .collect();
        let target = col(column).ok_or(format!("no column {column}"))?;
        lines
            .map(|l| l.split(',').collect::<Vec<_>>())
            .filter(|cells| wanted.iter().all(|(i, v)| cells.get(*i) == Some(v)))
            .filter_map(|cells| cells.get(target).and_then(|c| c.parse().ok()))
            .collect()
    } else {
        let json: serde_json::Value =
            serde_json::from_str(&text).map_err(|e| format!("{}: {e}", quote.file))?;
        let [pointer] = &select[..] else {
            return Err("a JSON figure needs one path".into());
        };
        let mut nodes = vec![&json];
        for part in pointer.split('/') {
            nodes = nodes
                .into_iter()
                .flat_map(|node| -> Vec<&serde_json::Value> {
                    match (part, node) {
                        ("*", serde_json::Value::Array(items)) => items.iter().collect(),
                        (key, serde_json::Value::Array(items)) => key
                            .parse::<usize>()
                            .ok()
                            .and_then(|i| items.get(i))
                            .into_iter()
                            .collect(),
                        (key, node) => node.get(key).into_iter().collect(),
                    }
                })
                .collect();
        }
        nodes
            .into_iter()
            .filter_map(serde_json::Value::as_f64)
            .collect()
    };
    let reduced = match (reduce.as_deref(), &values[..]) {
        (_, []) => return Err("no value there".into()),
        (None, [v]) => *v,
        (None, _) => return Err(format!("{} values: say min, max or sum", values.len())),
        (Some("min"), v) => v.iter().copied().fold(f64::INFINITY, f64::min),
        (Some("max"), v) => v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        (Some(_), v) => v.iter().sum(),
    };
    Ok(reduced * scale)
}

/// The file's value `v` and the quote's `q`, both rounded as the quote `shown` is written:
/// to its decimals, or in exponent form to its significant digits.
fn rounded_as_quoted(v: f64, q: f64, shown: &str) -> (String, String) {
    let (mantissa, exponent) = shown
        .split_once('e')
        .map_or((shown, None), |(m, e)| (m, Some(e)));
    let decimals = mantissa.split_once('.').map_or(0, |(_, d)| d.len());
    match exponent {
        Some(_) => (format!("{v:.decimals$e}"), format!("{q:.decimals$e}")),
        None => (format!("{v:.decimals$}"), format!("{q:.decimals$}")),
    }
}

#[test]
fn every_quoted_figure_is_what_its_summary_says() {
    let mut checked = 0;
    let mut wrong = Vec::new();
    for document in documents() {
        for quote in quotes(&document) {
            checked += 1;
            let shown = quote.quoted.replace('−', "-").replace(',', "");
            let verdict = match (value(&quote), shown.parse::<f64>()) {
                (Ok(v), Ok(q)) => {
                    let (rounded, quoted) = rounded_as_quoted(v, q, &shown);
                    (rounded != quoted).then(|| format!("quoted {shown}, the file says {rounded}"))
                }
                (Err(e), _) => Some(e),
                (_, Err(_)) => Some(format!("no number before the marker (found {shown:?})")),
            };
            if let Some(why) = verdict {
                wrong.push(format!(
                    "{}:{}: {} {}: {why}",
                    quote.document.display(),
                    quote.line,
                    quote.file,
                    quote.selector.join(" ")
                ));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of {checked} quoted figures are stale:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
}

#[test]
fn a_stale_figure_is_caught() {
    let scratch = std::env::temp_dir().join(format!("quoted-{}.md", std::process::id()));
    std::fs::write(
        &scratch,
        "21<!-- fig docs/figures/walk/refit/summary.json steps_completed --> steps\n",
    )
    .unwrap();
    let quotes = quotes(&scratch);
    assert_eq!(quotes.len(), 1);
    assert_eq!(quotes[0].quoted, "21");
    assert_eq!(value(&quotes[0]).unwrap(), 20.0, "the refit walks 20 steps");
    std::fs::remove_file(&scratch).unwrap();
}

#[test]
fn plain_text_exponents_and_thousands_are_read() {
    let dir = std::env::temp_dir();
    let id = std::process::id();
    let summary = dir.join(format!("quoted-{id}.txt"));
    std::fs::write(
        &summary,
        "flash   122412 bytes   119.5 KiB\nram  19404 bytes\n  largest |u|  8.851e-13 over 20000.\n",
    )
    .unwrap();
    let s = summary.display();
    let scratch = dir.join(format!("quoted-{id}.md"));
    std::fs::write(
        &scratch,
        format!(
            "122,412<!-- fig {s} \"flash\" 1 --> B, 119.5<!-- fig {s} \"flash\" 2 --> KiB, \
             size 19,404<!-- fig {s} \"ram\" 1 -->, 8.9e-13<!-- fig {s} \"ram\" \"|u|\" 1 -->, \
             20,000<!-- fig {s} \"|u|\" 2 -->, 9.9e-13<!-- fig {s} \"|u|\" 1 -->\n"
        ),
    )
    .unwrap();
    let quotes = quotes(&scratch);
    let shown: Vec<&str> = quotes.iter().map(|q| q.quoted.as_str()).collect();
    assert_eq!(
        shown,
        ["122,412", "119.5", "19,404", "8.9e-13", "20,000", "9.9e-13"]
    );
    let values: Vec<f64> = quotes.iter().map(|q| value(q).unwrap()).collect();
    assert_eq!(
        values,
        [122412.0, 119.5, 19404.0, 8.851e-13, 20000.0, 8.851e-13]
    );
    let agree = |i: usize| {
        let shown = quotes[i].quoted.replace(',', "");
        let (a, b) = rounded_as_quoted(values[i], shown.parse().unwrap(), &shown);
        a == b
    };
    assert!((0..5).all(agree), "the first five quotes are right");
    assert!(!agree(5), "8.851e-13 is not 9.9e-13");
    std::fs::remove_file(&scratch).unwrap();
    std::fs::remove_file(&summary).unwrap();
}
