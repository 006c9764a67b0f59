//! Joining the outputs of shards (or of an interrupted, resumed run) into one file ordered by
//! case index: the same file as one unsharded run.

use super::error::SweepError;
use super::output::{format_of, read_output};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

/// What a merge did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct MergeSummary {
    /// Records written.
    pub records: usize,
    /// Records left out because another input already held the same case (same inputs and
    /// method; the first is kept).
    pub duplicates: usize,
    /// Partial last lines (cut off by a kill) left out.
    pub partial_lines: usize,
}

/// Merges `inputs` into `output`, ordered by case index. The output is written to a temporary
/// file beside it and renamed into place, so it is never left half-written; it may be one of the
/// inputs (this is how a finished sweep orders its own file).
///
/// # Errors
/// [`SweepError::MixedFormats`] if an input's extension differs from the output's,
/// [`SweepError::Conflict`] if two inputs hold the same case with different inputs or method,
/// and the read errors of [`read_output`](super::read_output) (a missing input is an error).
pub fn merge(inputs: &[PathBuf], output: &Path) -> Result<MergeSummary, SweepError> {
    let format = format_of(output)?;
    let mut by_case: BTreeMap<usize, (&Path, String, super::Record)> = BTreeMap::new();
    let mut summary = MergeSummary::default();
    for path in inputs {
        if format_of(path)? != format {
            return Err(SweepError::MixedFormats {
                path: path.clone(),
                output: output.to_path_buf(),
            });
        }
        let existing = read_output(path, format)?.ok_or_else(|| {
            SweepError::io(path, std::io::Error::from(std::io::ErrorKind::NotFound))
        })?;
        summary.partial_lines += usize::from(existing.partial_len > 0);
        for line in existing.lines {
            let case = line.record.case;
            match by_case.get(&case) {
                Some((first, _, kept)) => {
                    if kept.inputs() != line.record.inputs() || kept.method != line.record.method {
                        return Err(SweepError::Conflict {
                            case,
                            first: first.to_path_buf(),
                            second: path.clone(),
                        });
                    }
                    summary.duplicates += 1;
                }
                None => {
                    by_case.insert(case, (path.as_path(), line.text, line.record));
                }
            }
        }
    }
    let mut bytes = format.header().unwrap_or_default();
    for (_, text, _) in by_case.values() {
        bytes.extend_from_slice(text.as_bytes());
    }
    summary.records = by_case.len();
    write_atomically(output, &bytes)?;
    Ok(summary)
}

/// Writes `bytes` to a temporary file beside `path`, syncs it, and renames it over `path`.
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), SweepError> {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(".merge-tmp");
    let tmp = path.with_file_name(name);
    let result = std::fs::File::create(&tmp)
        .and_then(|mut f| f.write_all(bytes).and_then(|()| f.sync_all()))
        .and_then(|()| std::fs::rename(&tmp, path));
    result.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        SweepError::io(path, e)
    })
}
