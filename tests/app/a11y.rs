//! The screen-reader mirror (issue 29) natively: small egui UIs and the real
//! page in kittest, their AccessKit updates mirrored into DOM operations and
//! replayed into a model page read by role and name; the mirror's parts on
//! their own (units, fine steps, reorder, random trees, the live region).

mod dom;
mod mirror;
mod parts;
mod probe;
mod shell;
