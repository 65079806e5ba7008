//! The wasm heap's bytes in use: the global allocator wrapped in
//! [`cap::Cap`], which counts what is allocated and not yet freed. Linear
//! memory never shrinks, and the allocator takes new pages whenever
//! fragmentation leaves no free block for a frame's mesh, so the memory's
//! size is no measure of what the page keeps; this count is.

use std::alloc::System;

#[global_allocator]
static ALLOCATOR: cap::Cap<System> = cap::Cap::new(System, usize::MAX);

/// Bytes allocated and not yet freed.
pub fn bytes_in_use() -> usize {
    ALLOCATOR.allocated()
}
