//! Reading a sweep output back (for resume and merge), tolerating a partial last line, and
//! appending whole lines to it.

use super::error::SweepError;
use super::record::{OutputFormat, Record};
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// One complete record line of an existing output.
#[derive(Debug, Clone)]
pub struct ExistingLine {
    /// Line number, from 1 (the CSV header is line 1).
    pub line: usize,
    /// The record.
    pub record: Record,
    /// The line as written, newline included (merges copy it unchanged).
    pub text: String,
}

/// What an existing output holds.
#[derive(Debug, Clone)]
pub struct ExistingOutput {
    /// The complete record lines, in file order.
    pub lines: Vec<ExistingLine>,
    /// Bytes up to and including the last newline (what a resume keeps).
    pub complete_len: u64,
    /// Bytes after the last newline: a line cut off by a kill (0 if none).
    pub partial_len: u64,
    /// Whether the file holds a complete header line (always `true` for JSON Lines).
    pub has_header: bool,
}

/// The format of `path`, from its extension.
///
/// # Errors
/// [`SweepError::UnknownFormat`].
pub fn format_of(path: &Path) -> Result<OutputFormat, SweepError> {
    OutputFormat::from_path(path).ok_or_else(|| SweepError::UnknownFormat {
        path: path.to_path_buf(),
    })
}

/// Reads the output at `path`, or `None` if there is no such file. A last line without its
/// newline (cut off by a kill) is left out and counted in `partial_len`.
///
/// # Errors
/// [`SweepError::Io`], [`SweepError::Header`] for a CSV header of another layout,
/// [`SweepError::BadLine`] for a complete line that is not a record.
pub fn read_output(
    path: &Path,
    format: OutputFormat,
) -> Result<Option<ExistingOutput>, SweepError> {
    let bytes = match std::fs::read(path) {
        Ok(b) => b,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(SweepError::io(path, e)),
    };
    let complete_len = bytes.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    let complete = &bytes[..complete_len];
    let text = std::str::from_utf8(complete).map_err(|e| SweepError::BadLine {
        path: path.to_path_buf(),
        line: complete[..e.valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
            + 1,
        message: "not UTF-8".to_string(),
    })?;
    let mut lines = Vec::new();
    let mut has_header = format.header().is_none();
    for (i, line) in text.split_inclusive('\n').enumerate() {
        let number = i + 1;
        if i == 0 {
            if let Some(header) = format.header() {
                if line.as_bytes() != header.as_slice() {
                    return Err(SweepError::Header {
                        path: path.to_path_buf(),
                    });
                }
                has_header = true;
                continue;
            }
        }
        let body = line.trim_end_matches('\n');
        let record = format.decode(body).map_err(|message| SweepError::BadLine {
            path: path.to_path_buf(),
            line: number,
            message,
        })?;
        lines.push(ExistingLine {
            line: number,
            record,
            text: line.to_string(),
        });
    }
    Ok(Some(ExistingOutput {
        lines,
        complete_len: complete_len as u64,
        partial_len: (bytes.len() - complete_len) as u64,
        has_header,
    }))
}

/// An output file open for appending whole lines, shared by the worker threads.
#[derive(Debug)]
pub struct LineWriter {
    path: PathBuf,
    format: OutputFormat,
    file: Mutex<File>,
}

impl LineWriter {
    /// Opens `path` for appending, after cutting off a partial last line of `complete_len` bytes
    /// (from [`read_output`]) and writing the header if the file has none.
    ///
    /// # Errors
    /// [`SweepError::Io`].
    pub fn open(
        path: &Path,
        format: OutputFormat,
        existing: Option<&ExistingOutput>,
    ) -> Result<Self, SweepError> {
        let io = |e| SweepError::io(path, e);
        let file = OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .map_err(io)?;
        match existing {
            Some(e) if e.partial_len > 0 => file.set_len(e.complete_len).map_err(io)?,
            Some(_) => {}
            None => file.set_len(0).map_err(io)?,
        }
        let writer = Self {
            path: path.to_path_buf(),
            format,
            file: Mutex::new(file),
        };
        if !existing.is_some_and(|e| e.has_header) {
            if let Some(header) = format.header() {
                writer.write_bytes(&header)?;
            }
        }
        Ok(writer)
    }

    /// Appends one record as one complete line: a single `write_all` of the whole encoded line
    /// under the lock, then a flush, so that a kill leaves only whole lines (a cut-off line can
    /// only come from a failing disk, and a resume removes it).
    ///
    /// # Errors
    /// [`SweepError::Io`].
    pub fn write(&self, record: &Record) -> Result<(), SweepError> {
        self.write_bytes(&self.format.encode(record))
    }

    fn write_bytes(&self, bytes: &[u8]) -> Result<(), SweepError> {
        let mut file = self.file.lock().unwrap_or_else(|p| p.into_inner());
        file.write_all(bytes)
            .and_then(|()| file.flush())
            .map_err(|e| SweepError::io(&self.path, e))
    }
}
