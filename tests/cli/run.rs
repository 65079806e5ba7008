//! Runs the built `lcl` under a time limit, so that a test of a refused
//! input fails (instead of hanging) if the binary starts the work anyway.

#![allow(clippy::disallowed_methods)] // a test may read the clock and start threads

use std::io::{BufRead, BufReader, Read};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// How a run ended.
pub struct Outcome {
    /// The exit code; `None` if killed (the time limit) or ended by a signal.
    pub code: Option<i32>,
    pub stdout: String,
    pub stderr: String,
    pub timed_out: bool,
}

/// `lcl ARGS` with stdout and stderr piped.
pub fn command(args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_lcl"));
    c.args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    c
}

/// Reads a pipe to its end, or only its first `lines` lines and then closes
/// it (as `head` does).
fn collect(
    pipe: Option<impl Read + Send + 'static>,
    lines: Option<usize>,
) -> std::thread::JoinHandle<String> {
    std::thread::spawn(move || {
        let Some(pipe) = pipe else {
            return String::new();
        };
        let mut r = BufReader::new(pipe);
        let mut text = Vec::new();
        match lines {
            None => {
                let _ = r.read_to_end(&mut text);
            }
            Some(n) => {
                for _ in 0..n {
                    if r.read_until(b'\n', &mut text).unwrap_or(0) == 0 {
                        break;
                    }
                }
            }
        }
        String::from_utf8_lossy(&text).into_owned()
    })
}

/// Runs `cmd`, killing it after `limit`; piped output is collected.
pub fn finish(cmd: Command, limit: Duration) -> Outcome {
    finish_reading(cmd, limit, None)
}

/// Like [`finish`], but closes stdout after its first `stdout_lines` lines.
pub fn finish_reading(mut cmd: Command, limit: Duration, stdout_lines: Option<usize>) -> Outcome {
    let t0 = Instant::now();
    let mut child = cmd.spawn().expect("start lcl");
    let out = collect(child.stdout.take(), stdout_lines);
    let err = collect(child.stderr.take(), None);
    let mut timed_out = false;
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait for lcl") {
            break status;
        }
        if t0.elapsed() > limit {
            timed_out = true;
            let _ = child.kill();
            break child.wait().expect("wait for lcl");
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    Outcome {
        code: status.code(),
        stdout: out.join().expect("stdout reader"),
        stderr: err.join().expect("stderr reader"),
        timed_out,
    }
}

/// `lcl ARGS`, at most `secs` seconds.
pub fn run(args: &[&str], secs: u64) -> Outcome {
    finish(command(args), Duration::from_secs(secs))
}
