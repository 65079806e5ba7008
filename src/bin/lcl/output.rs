//! The CLI's standard output. Every table and JSON document goes through
//! [`Out`], whose writes return an error instead of panicking as `println!`
//! does on a full disk or a closed pipe; `main` turns a closed pipe (a reader
//! such as `head` that stopped early) into a quiet success and any other write
//! error into a message and exit code 1.

use std::fmt;
use std::io::{self, BufWriter, Stdout, Write};

use serde_json::Value;

/// Buffered standard output (flushed by `main` at the end of the run).
pub struct Out {
    w: BufWriter<Stdout>,
}

/// A failed write to standard output.
#[derive(Debug)]
pub struct OutputError(io::Error);

impl OutputError {
    /// The reader closed the pipe: nobody wants the rest of the output.
    pub fn is_closed_pipe(&self) -> bool {
        self.0.kind() == io::ErrorKind::BrokenPipe
    }
}

impl fmt::Display for OutputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "cannot write output: {}", self.0)
    }
}

impl Out {
    /// The process' standard output.
    pub fn stdout() -> Self {
        Self {
            w: BufWriter::new(io::stdout()),
        }
    }

    /// The target of `write!` and `writeln!`: `writeln!(out, ...)?` in a
    /// command returns its [`OutputError`].
    pub fn write_fmt(&mut self, args: fmt::Arguments<'_>) -> Result<(), OutputError> {
        self.w.write_fmt(args).map_err(OutputError)
    }

    /// `value` as pretty JSON and a newline.
    pub fn json(&mut self, value: &Value) -> Result<(), OutputError> {
        writeln!(self, "{value:#}")
    }

    /// Writes what is buffered.
    pub fn flush(&mut self) -> Result<(), OutputError> {
        self.w.flush().map_err(OutputError)
    }
}

/// A line on standard error. A failure to write it is ignored: there is no
/// channel left to report it on (`eprintln!` would panic instead).
pub fn warn(args: fmt::Arguments<'_>) {
    let mut err = io::stderr().lock();
    let _ = err.write_fmt(args);
    let _ = err.write_all(b"\n");
}
