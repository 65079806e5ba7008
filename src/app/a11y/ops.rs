//! The changes to the page's elements that carry one tree update over: the
//! DOM side applies them in order, each a call or two of the DOM.

use egui::accesskit::NodeId;

use super::element::{Attr, Tag};

/// One change to the mirrored elements.
#[derive(Clone, Debug, PartialEq)]
pub enum DomOp {
    /// Make a detached element for `id` (its `id` attribute is
    /// [`super::dom_id`], its fixed attributes [`Tag::fixed_attrs`]).
    Create {
        /// The node.
        id: NodeId,
        /// Its element.
        tag: Tag,
    },
    /// Set an attribute ([`Attr::Value`]: the input's value property).
    SetAttr {
        /// The node.
        id: NodeId,
        /// Which attribute.
        attr: Attr,
        /// Its value.
        value: String,
    },
    /// Remove an attribute.
    RemoveAttr {
        /// The node.
        id: NodeId,
        /// Which attribute.
        attr: Attr,
    },
    /// Replace the element's text.
    SetText {
        /// The node.
        id: NodeId,
        /// The text ("" for none).
        text: String,
    },
    /// Put the element into `parent` before `before` (at the end if none);
    /// the root goes into the mirror's container (`parent` none).
    Insert {
        /// The node.
        id: NodeId,
        /// Its parent's node, or none for the container.
        parent: Option<NodeId>,
        /// The sibling it goes before.
        before: Option<NodeId>,
    },
    /// Take the element out of the page and forget it.
    Remove {
        /// The node.
        id: NodeId,
    },
    /// Keyboard focus moved to this node in egui (the DOM side decides
    /// whether the page's focus follows).
    Focus {
        /// The node.
        id: NodeId,
    },
}
