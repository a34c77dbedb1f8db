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
//! of an array, reduced by `min`, `max` or `sum`) or a CSV table (the column of the row whose
//! named columns have the given values). `×S` scales the value. The quoted number must equal
//! the file's value rounded to as many decimals as the quote shows.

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
                .take_while(|c| c.is_ascii_digit() || *c == '.' || *c == '-' || *c == '−')
                .collect::<Vec<_>>()
                .into_iter()
                .rev()
                .collect();
            let after = &rest[start + "<!-- fig ".len()..];
            let end = after.find("-->").unwrap_or(after.len());
            let mut words = after[..end].split_whitespace().map(str::to_owned);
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
    let values: Vec<f64> = if quote.file.ends_with(".csv") {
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

#[test]
fn every_quoted_figure_is_what_its_summary_says() {
    let mut checked = 0;
    let mut wrong = Vec::new();
    for document in documents() {
        for quote in quotes(&document) {
            checked += 1;
            let shown = quote.quoted.replace('−', "-");
            let decimals = shown.split_once('.').map_or(0, |(_, d)| d.len());
            let verdict = match (value(&quote), shown.parse::<f64>()) {
                (Ok(v), Ok(q)) => {
                    let rounded = format!("{v:.decimals$}");
                    let quoted = format!("{q:.decimals$}");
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
