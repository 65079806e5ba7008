//! The wasm heap's bytes in use, for `lcl_status()` and the learning
//! workers' messages: the module's global allocator (the page's and each
//! worker's) wrapped in [`cap::Cap`], which counts the bytes requested and
//! not yet freed. Linear memory never shrinks and also grows with
//! fragmentation, so its size is no measure of what the module keeps.

use std::alloc::System;

#[global_allocator]
static ALLOCATOR: cap::Cap<System> = cap::Cap::new(System, usize::MAX);

/// Bytes allocated and not yet freed.
pub fn bytes_in_use() -> usize {
    ALLOCATOR.allocated()
}
