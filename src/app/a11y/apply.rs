//! Carrying a planned update over ([`Mirror::update`]'s last step): each
//! changed element described anew or made, then its children put in order;
//! children before their parents, so that every element exists before it is
//! inserted.

use egui::accesskit::{NodeId, TreeUpdate};

use super::mirror::{Mirror, Mirrored, Planned};
use super::order::reorder;
use super::{DomOp, Element, diff};

impl Mirror {
    /// Applies the plan: children before their parents, so that every
    /// element exists before it is inserted.
    pub(super) fn apply(
        &mut self,
        update: &TreeUpdate,
        plan: &mut [Planned],
        ops: &mut Vec<DomOp>,
    ) {
        // Elements made anew in this update, which their parent must insert.
        let mut made: Vec<NodeId> = Vec::new();
        for p in plan.iter_mut().rev() {
            let Some(fresh) = self.apply_element(update, p, ops) else {
                continue;
            };
            let Some(m) = self.nodes.get_mut(&p.id) else {
                continue;
            };
            m.neighbours = p.neighbours;
            let new_children = p.children.take();
            let target = new_children.as_ref().unwrap_or(&m.children);
            let any_made = !made.is_empty() && target.iter().any(|c| made.contains(c));
            if fresh || any_made || new_children.is_some() {
                let target = new_children.unwrap_or_else(|| m.children.clone());
                let old_order: Vec<NodeId> = match fresh {
                    true => Vec::new(),
                    false => (m.children.iter())
                        .filter(|c| !made.contains(c))
                        .copied()
                        .collect(),
                };
                reorder(Some(p.id), &old_order, &target, ops);
                made.retain(|c| !target.contains(c));
                m.children = target;
            }
            if fresh {
                made.push(p.id);
            }
            if p.parent.is_none() && (fresh || self.placed_root != Some(p.id)) {
                self.placed_root = Some(p.id);
                ops.push(DomOp::Insert {
                    id: p.id,
                    parent: None,
                    before: None,
                });
            }
        }
    }

    /// Carries a planned node's element over; whether it was made anew
    /// (none if the node is gone).
    fn apply_element(
        &mut self,
        update: &TreeUpdate,
        p: &mut Planned,
        ops: &mut Vec<DomOp>,
    ) -> Option<bool> {
        let Some(new) = p.described.take() else {
            return self.nodes.contains_key(&p.id).then_some(false);
        };
        let node = self.node(update, p.id)?.clone();
        let fresh = match self.nodes.get(&p.id) {
            Some(m) if m.described.element.tag == new.element.tag => {
                diff::element(p.id, &m.described.element, &new.element, ops);
                false
            }
            Some(_) => {
                ops.push(DomOp::Remove { id: p.id });
                create(p.id, &new.element, ops);
                true
            }
            None => {
                create(p.id, &new.element, ops);
                true
            }
        };
        let children = self.nodes.remove(&p.id).map(|m| m.children);
        let m = Mirrored {
            node,
            described: new,
            parent_origin: p.parent_origin,
            children: children.unwrap_or_default(),
            neighbours: p.neighbours,
        };
        self.nodes.insert(p.id, m);
        Some(fresh)
    }
}

/// The operations that make `element` for `id`.
fn create(id: NodeId, element: &Element, ops: &mut Vec<DomOp>) {
    ops.push(DomOp::Create {
        id,
        tag: element.tag,
    });
    diff::element(id, &Element::new(element.tag), element, ops);
}
