//! Running cases in parallel: a fixed rayon pool with one solver state per worker thread, a
//! progress bar on a terminal, and the resumable file output.

use super::case::Case;
use super::error::SweepError;
use super::merge::{merge, MergeSummary};
use super::output::{format_of, read_output, LineWriter};
use super::record::{Record, Status};
use super::shard::Shard;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::collections::HashSet;
use std::io::IsTerminal;
use std::path::Path;
use std::sync::Mutex;
use std::time::Instant;

/// How to run: worker threads and the progress bar.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RunSettings {
    /// Worker threads; 0 means one per core.
    pub threads: usize,
    /// Draw a progress bar on stderr. Default: only when stderr is a terminal.
    pub progress: bool,
}

impl Default for RunSettings {
    fn default() -> Self {
        Self {
            threads: 0,
            progress: std::io::stderr().is_terminal(),
        }
    }
}

/// Solves `cases` in parallel and hands each record to `sink` as soon as it is done (from the
/// worker threads, in completion order). `init` makes one solver state per worker thread (a
/// solver workspace, scratch buffers), which `solve` reuses for every case that thread runs.
/// Every record passes [`Record::ensure_finite`] before it reaches the sink. Stops at the first
/// sink error.
///
/// # Errors
/// [`SweepError::ThreadPool`], or the first error of `sink`.
pub fn run_sweep<S, I, F, W>(
    cases: &[Case],
    settings: &RunSettings,
    init: I,
    solve: F,
    sink: W,
) -> Result<(), SweepError>
where
    S: Send,
    I: Fn() -> S + Sync,
    F: Fn(&mut S, &Case) -> Record + Sync,
    W: Fn(Record) -> Result<(), SweepError> + Sync,
{
    let threads = if settings.threads == 0 {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    } else {
        settings.threads
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| SweepError::ThreadPool {
            threads,
            message: e.to_string(),
        })?;
    let states: Vec<Mutex<Option<S>>> = (0..threads).map(|_| Mutex::new(None)).collect();
    let bar = progress_bar(cases.len(), settings.progress);
    let result = pool.install(|| {
        cases.par_iter().try_for_each(|case| {
            let worker = rayon::current_thread_index().unwrap_or(0) % threads;
            // Uncontended: only this worker thread ever locks its slot.
            let mut slot = states[worker].lock().unwrap_or_else(|p| p.into_inner());
            let state = slot.get_or_insert_with(&init);
            let mut record = solve(state, case);
            drop(slot);
            record.ensure_finite();
            sink(record)?;
            bar.inc(1);
            Ok(())
        })
    });
    bar.finish_and_clear();
    result
}

/// Solves `cases` in parallel and returns the records in case order (for studies that keep the
/// results in memory).
///
/// # Errors
/// [`SweepError::ThreadPool`].
pub fn collect_sweep<S, I, F>(
    cases: &[Case],
    settings: &RunSettings,
    init: I,
    solve: F,
) -> Result<Vec<Record>, SweepError>
where
    S: Send,
    I: Fn() -> S + Sync,
    F: Fn(&mut S, &Case) -> Record + Sync,
{
    let out = Mutex::new(Vec::with_capacity(cases.len()));
    run_sweep(cases, settings, init, solve, |r| {
        out.lock().unwrap_or_else(|p| p.into_inner()).push(r);
        Ok(())
    })?;
    let mut records = out.into_inner().unwrap_or_else(|p| p.into_inner());
    records.sort_by_key(|r| r.case);
    Ok(records)
}

fn progress_bar(len: usize, show: bool) -> ProgressBar {
    if !show {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(len as u64);
    let style = ProgressStyle::with_template(
        "{elapsed_precise} [{wide_bar}] {pos}/{len} cases, {rate} cases/s, eta {eta}",
    )
    .map(|s| {
        s.with_key(
            "rate",
            |state: &indicatif::ProgressState, w: &mut dyn std::fmt::Write| {
                let _ = write!(w, "{:.0}", state.per_sec());
            },
        )
    })
    .unwrap_or_else(|_| ProgressStyle::default_bar());
    bar.set_style(style);
    bar
}

/// A sweep written to a file: which cases, by which method, which shard, where.
#[derive(Debug, Clone, Copy)]
pub struct SweepJob<'a> {
    /// Every case of the sweep (all shards).
    pub cases: &'a [Case],
    /// The method's name, written in each record and checked on resume.
    pub method: &'a str,
    /// The part of the sweep to run.
    pub shard: Shard,
    /// The output (`.jsonl`, `.ndjson` or `.csv`).
    pub output: &'a Path,
    /// Threads and progress bar.
    pub settings: RunSettings,
}

/// What a file sweep did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepSummary {
    /// Cases in this shard.
    pub shard_cases: usize,
    /// Cases already in the output (skipped).
    pub resumed: usize,
    /// Cases solved now.
    pub solved: usize,
    /// Of those, cases the route refused (status `error`).
    pub failed: usize,
    /// A partial last line (from a kill) was cut off before resuming.
    pub cut_partial_line: bool,
    /// Wall time of the solves, s.
    pub seconds: f64,
}

/// Runs the job's shard into its output, resuming: cases already in the output are skipped, a
/// partial last line is cut off first, and every existing record must be a case of this sweep
/// (same index, inputs and method). Each record is appended as one whole line as soon as it is
/// solved; when every case of the shard is in, the file is rewritten in case order (atomically),
/// so a finished run, and a merge of finished shards, give the same file.
///
/// # Errors
/// [`SweepError`]: unknown format, unreadable or foreign output, I/O, thread pool.
pub fn sweep_to_file<S, I, F>(
    job: &SweepJob<'_>,
    init: I,
    solve: F,
) -> Result<SweepSummary, SweepError>
where
    S: Send,
    I: Fn() -> S + Sync,
    F: Fn(&mut S, &Case) -> Record + Sync,
{
    let path = job.output;
    let format = format_of(path)?;
    let existing = read_output(path, format)?;
    let mut done = HashSet::new();
    if let Some(e) = &existing {
        for line in &e.lines {
            let r = &line.record;
            let mismatch = |reason: String| SweepError::Mismatch {
                path: path.to_path_buf(),
                line: line.line,
                case: r.case,
                reason,
            };
            let case = job.cases.get(r.case).ok_or_else(|| {
                mismatch(format!("is past the sweep's {} cases", job.cases.len()))
            })?;
            if case.inputs != r.inputs() {
                return Err(mismatch("has other inputs than this sweep's".to_string()));
            }
            if r.method != job.method {
                return Err(mismatch(format!(
                    "was solved by {}, not {}",
                    r.method, job.method
                )));
            }
            done.insert(r.case);
        }
    }
    let todo: Vec<Case> = job
        .cases
        .iter()
        .filter(|c| job.shard.contains(c.index) && !done.contains(&c.index))
        .copied()
        .collect();
    let shard_cases = job
        .cases
        .iter()
        .filter(|c| job.shard.contains(c.index))
        .count();
    let writer = LineWriter::open(path, format, existing.as_ref())?;
    let failed = std::sync::atomic::AtomicUsize::new(0);
    let start = Instant::now();
    run_sweep(&todo, &job.settings, init, solve, |r| {
        if r.status == Status::Error {
            failed.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        }
        writer.write(&r)
    })?;
    let seconds = start.elapsed().as_secs_f64();
    drop(writer);
    let _: MergeSummary = merge(&[path.to_path_buf()], path)?;
    Ok(SweepSummary {
        shard_cases,
        resumed: shard_cases - todo.len(),
        solved: todo.len(),
        failed: failed.into_inner(),
        cut_partial_line: existing.is_some_and(|e| e.partial_len > 0),
        seconds,
    })
}
