//! The typed error of running, resuming and merging sweeps. Each message names the file (and the
//! line) it is about.

use super::case::CaseError;
use std::path::PathBuf;

/// Why a sweep, a resume or a merge failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SweepError {
    /// The cases could not be built (before anything was written).
    #[error(transparent)]
    Cases(#[from] CaseError),
    /// Reading or writing a file failed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The output's extension names no format.
    #[error("{}: unknown output format: the name must end in .jsonl, .ndjson or .csv", path.display())]
    UnknownFormat {
        /// The file.
        path: PathBuf,
    },
    /// A CSV file's header is not the one this version writes.
    #[error("{}: line 1: the CSV header differs from this version's: write to a new file", path.display())]
    Header {
        /// The file.
        path: PathBuf,
    },
    /// A complete line is not a record.
    #[error("{}: line {line}: not a sweep record: {message}", path.display())]
    BadLine {
        /// The file.
        path: PathBuf,
        /// The line, from 1.
        line: usize,
        /// The parser's message.
        message: String,
    },
    /// A record in an existing output is not a case of this sweep (other grids, model or method).
    #[error(
        "{}: line {line}: case {case} {reason}: this output belongs to another sweep; write to a \
         new file",
        path.display()
    )]
    Mismatch {
        /// The file.
        path: PathBuf,
        /// The line, from 1.
        line: usize,
        /// The record's case index.
        case: usize,
        /// What differs.
        reason: String,
    },
    /// Two shards hold the same case with different inputs or method.
    #[error("case {case}: {} and {} disagree on its inputs or method", first.display(), second.display())]
    Conflict {
        /// The case index.
        case: usize,
        /// The first file that holds it.
        first: PathBuf,
        /// The other.
        second: PathBuf,
    },
    /// Merge inputs of different formats, or of another format than the output.
    #[error("{}: not in the output's format ({}): merge files of one format", path.display(), output.display())]
    MixedFormats {
        /// The odd input.
        path: PathBuf,
        /// The output.
        output: PathBuf,
    },
    /// The worker pool could not be started.
    #[error("starting {threads} worker threads: {message}")]
    ThreadPool {
        /// Threads requested.
        threads: usize,
        /// Why.
        message: String,
    },
}

impl SweepError {
    pub(crate) fn io(path: &std::path::Path, source: std::io::Error) -> Self {
        SweepError::Io {
            path: path.to_path_buf(),
            source,
        }
    }
}
