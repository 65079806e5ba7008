//! The published status (`lcl_status()`): the lab's [`Status`] and the last
//! frame's [`Recorder`], kept in a thread-local cell at the end of every
//! frame (wasm32 is single-threaded, so the cell is the one place both the
//! app and the exported function see). The records' names are joined into
//! the status' maps only when `lcl_status()` is called.

use std::cell::RefCell;

use crate::app::record::Recorder;
use crate::app::shell::Shell;
use crate::app::state::Status;

thread_local! {
    static STATUS: RefCell<(Status, Recorder)> = RefCell::new(Default::default());
}

/// Replaces the published status with `status` and the shell's last frame's
/// records (swapped: the shell records its next frame into the old storage).
pub fn publish(mut status: Status, shell: &mut Shell) {
    status.wasm_memory_bytes = core::arch::wasm32::memory_size(0) * 65536;
    status.wasm_heap_bytes = super::heap::bytes_in_use();
    STATUS.with(|s| {
        let mut published = s.borrow_mut();
        published.0 = status;
        shell.swap_records(&mut published.1);
    });
}

/// The published status as JSON.
pub fn to_json() -> String {
    STATUS.with(|s| {
        let (status, recorded) = &mut *s.borrow_mut();
        recorded.fill(status);
        serde_json::to_string(status).unwrap_or_else(|_| {
            r#"{"ready":false,"error":"status serialization failed"}"#.to_owned()
        })
    })
}

/// Adds a time to the published records (work done after the frame's
/// records were published: the screen-reader mirror's), ms.
pub fn add_time(name: &'static str, ms: f64) {
    STATUS.with(|s| s.borrow_mut().1.time(name, ms));
}
