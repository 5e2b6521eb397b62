//! Standard output for the commands. A reader that closes the pipe early
//! (`trackride simulate | head -3`) has seen what it wanted: the rest of the text is dropped,
//! the command finishes its work (its files are written) and exits 0 without a message. Any
//! other write error (a full disk under `> file`) is kept and reported when the command ends.
//! `main.rs` routes `print!` and `println!` here.

use std::io::{self, Write};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

/// Set once the reader is gone: nothing more is written.
static CLOSED: AtomicBool = AtomicBool::new(false);
/// The first write error other than a closed pipe.
static FAILED: Mutex<Option<io::Error>> = Mutex::new(None);

fn write(args: std::fmt::Arguments<'_>, newline: bool) {
    if CLOSED.load(Ordering::Relaxed) {
        return;
    }
    let mut out = io::stdout().lock();
    let mut r = out.write_fmt(args);
    if newline && r.is_ok() {
        r = out.write_all(b"\n");
    }
    if let Err(e) = r {
        failed(e);
    }
}

fn failed(e: io::Error) {
    CLOSED.store(true, Ordering::Relaxed);
    if e.kind() != io::ErrorKind::BrokenPipe {
        let mut first = FAILED.lock().unwrap_or_else(|p| p.into_inner());
        first.get_or_insert(e);
    }
}

pub fn print(args: std::fmt::Arguments<'_>) {
    write(args, false);
}

pub fn println(args: std::fmt::Arguments<'_>) {
    write(args, true);
}

/// Flush what is buffered; the first write error that was not a closed pipe, if any.
pub fn finish() -> Option<io::Error> {
    if !CLOSED.load(Ordering::Relaxed)
        && let Err(e) = io::stdout().lock().flush()
    {
        failed(e);
    }
    FAILED.lock().unwrap_or_else(|p| p.into_inner()).take()
}

/// `eprint!`/`eprintln!` for the commands: a closed standard error loses the message but never
/// stops the command.
pub fn eprint(args: std::fmt::Arguments<'_>, newline: bool) {
    let mut err = io::stderr().lock();
    let _ = err.write_fmt(args);
    if newline {
        let _ = err.write_all(b"\n");
    }
}
