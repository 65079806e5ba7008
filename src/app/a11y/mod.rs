//! The page for screen readers: egui's AccessKit tree mirrored into hidden
//! HTML elements over the canvas, with roles, names, values and states, and
//! what a student does to those elements sent back to egui as AccessKit
//! action requests.
//!
//! eframe's web runner drops egui's `accesskit_update` ("not currently
//! implemented"), and AccessKit's own web adapter (its `web-basics` work)
//! stalled at roles and labels. `Spodeian/egui-web-accesskit` does this for
//! egui 0.37, but it is not in the crate registry, so the page cannot
//! depend on it by version and offline builds; this module is ours, and
//! holds what the page needs: the controls egui draws, labels and lesson
//! text, sliders with their units.
//!
//! This part is plain Rust, tested natively: from each `TreeUpdate`
//! ([`Mirror::update`]) the DOM operations ([`DomOp`]) that carry it over,
//! as diffs (an unchanged tree gives none); from each DOM event
//! ([`DomInput`]) the action requests ([`Mirror::requests`]); the live
//! region's text ([`LiveRegion`]). The browser side (`app::web`) applies
//! the operations and listens to the elements.
//!
//! Each element sits over its widget (position absolute, at the node's
//! bounds), inside a container that is transparent and lets every pointer
//! event through to the canvas (`opacity: 0`, `pointer-events: none`): a
//! screen reader's focus outline and a phone's touch exploration find the
//! control where it is drawn, while the mouse and touch still reach egui.
//! Reading order, and the order Tab moves in, is tree order.

mod actions;
mod apply;
mod cadence;
mod describe;
mod diff;
mod element;
mod live;
mod mirror;
mod ops;
mod order;
mod roles;
pub mod semantics;
mod value_text;

pub use actions::{DomInput, PAGE_STEPS, Step};
pub use cadence::{TREE_EVERY_MS, TreeCadence, is_input, is_tree_frame, set_tree_frame};
pub use describe::{Control, Described};
pub use element::{Attr, Element, Tag, dom_id, node_of_dom_id};
pub use live::{LiveRegion, MAX_CHARS};
pub use mirror::Mirror;
pub use ops::DomOp;
pub use order::reorder;
pub use roles::Kind;
pub use value_text::{fine_step, short_number, shown_resolution, unit_of, value_text};
