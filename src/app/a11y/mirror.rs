//! [`Mirror`]: the page's elements as the AccessKit tree last described
//! them, and the [`DomOp`]s that carry each new [`TreeUpdate`] over.
//!
//! egui sends the whole tree every frame (a node it leaves out is gone), so
//! the mirror diffs: a node whose AccessKit data, parent position,
//! neighbours, and the nodes it reads (a slider's number field and label, a
//! number field's slider) are unchanged is not described again, a parent
//! whose children kept their order is not reordered, and an unchanged tree
//! gives no operation (and allocates nothing).

use std::collections::{HashMap, HashSet};

use egui::accesskit::{Node, NodeId, TreeUpdate};

use super::DomOp;
use super::describe::{Described, Place, describe};
use super::element::Element;
use super::roles::{Kind, html_of};

/// A node as it was last mirrored.
pub(super) struct Mirrored {
    pub(super) node: Node,
    pub(super) described: Described,
    /// The corner its position was measured from (its parent's), CSS px.
    pub(super) parent_origin: [f64; 2],
    /// Its mirrored children, in page order.
    pub(super) children: Vec<NodeId>,
    /// Its previous and next siblings (a slider and its number field read
    /// each other there).
    pub(super) neighbours: [Option<NodeId>; 2],
}

/// What this update changes at one reached node (tree order).
pub(super) struct Planned {
    pub(super) id: NodeId,
    pub(super) parent: Option<NodeId>,
    pub(super) parent_origin: [f64; 2],
    pub(super) neighbours: [Option<NodeId>; 2],
    /// Its new description, if it changed.
    pub(super) described: Option<Described>,
    /// Its new mirrored children, if they changed.
    pub(super) children: Option<Vec<NodeId>>,
}

/// The mirrored tree.
#[derive(Default)]
pub struct Mirror {
    pub(super) nodes: HashMap<NodeId, Mirrored>,
    root: Option<NodeId>,
    focus: Option<NodeId>,
    scale: f64,
    // Buffers kept between updates.
    index: HashMap<NodeId, usize>,
    changed: HashSet<NodeId>,
    reached: HashMap<NodeId, Option<NodeId>>,
    plan: Vec<Planned>,
    /// The node whose element is in the container.
    pub(super) placed_root: Option<NodeId>,
    /// Nodes described in the last update.
    described: usize,
}

impl Mirror {
    /// An empty mirror.
    pub fn new() -> Self {
        Self::default()
    }

    /// Takes `update` in (`css_px_per_point`: CSS px per egui point) and
    /// returns the changes to the page, in the order to apply them.
    pub fn update(&mut self, update: &TreeUpdate, css_px_per_point: f64) -> Vec<DomOp> {
        self.index.clear();
        self.index
            .extend(update.nodes.iter().enumerate().map(|(i, (id, _))| (*id, i)));
        if let Some(tree) = &update.tree {
            self.root = Some(tree.root);
        }
        let rescaled = css_px_per_point != self.scale;
        self.scale = css_px_per_point;
        let mut changed = std::mem::take(&mut self.changed);
        changed.clear();
        changed.extend((update.nodes.iter()).filter_map(|(id, node)| {
            let same = self.nodes.get(id).is_some_and(|m| m.node == *node);
            (!same).then_some(*id)
        }));
        let mut reached = std::mem::take(&mut self.reached);
        let mut plan = std::mem::take(&mut self.plan);
        reached.clear();
        plan.clear();
        if let Some(root) = self.root {
            let visit = Visit {
                id: root,
                parent: None,
                siblings: &[],
                position: 0,
                parent_origin: [0.0, 0.0],
                forced: rescaled,
            };
            self.plan_node(update, &visit, &changed, &mut reached, &mut plan);
        }
        self.described = plan.iter().filter(|p| p.described.is_some()).count();
        let mut ops = self.remove_unreached(&reached);
        self.apply(update, &mut plan, &mut ops);
        self.follow_focus(update, &mut ops);
        self.changed = changed;
        self.reached = reached;
        self.plan = plan;
        ops
    }

    /// The node `id` of this update (egui sends the whole tree each frame:
    /// a node it leaves out is gone).
    pub(super) fn node<'a>(&self, update: &'a TreeUpdate, id: NodeId) -> Option<&'a Node> {
        let i = *self.index.get(&id)?;
        update.nodes.get(i).map(|(_, n)| n)
    }

    /// Plans `visit.id` and its subtree, in tree order; whether it is
    /// mirrored here (a node reached before, a text run, a missing id: no).
    fn plan_node(
        &self,
        update: &TreeUpdate,
        visit: &Visit<'_>,
        changed: &HashSet<NodeId>,
        reached: &mut HashMap<NodeId, Option<NodeId>>,
        plan: &mut Vec<Planned>,
    ) -> bool {
        let id = visit.id;
        let Some(node) = self.node(update, id) else {
            return false;
        };
        let skipped = html_of(node.role(), None, visit.parent.is_none()).2 == Kind::Skipped;
        if skipped || reached.contains_key(&id) {
            return false; // A node listed twice (or a cycle) is mirrored once.
        }
        reached.insert(id, visit.parent);
        let before = visit.position.checked_sub(1);
        let neighbours = [before, Some(visit.position + 1)]
            .map(|i| i.and_then(|i| visit.siblings.get(i)).copied());
        let old = self.nodes.get(&id);
        let rebuild = visit.forced
            || old.is_none_or(|m| {
                changed.contains(&id)
                    || m.parent_origin != visit.parent_origin
                    || (matches!(m.described.kind, Kind::Slider | Kind::Numeric)
                        && m.neighbours != neighbours)
                    || m.described
                        .reads
                        .iter()
                        .flatten()
                        .any(|r| changed.contains(r))
            });
        let described = rebuild.then(|| {
            let lookup = |id| self.node(update, id);
            let place = Place {
                lookup: &lookup,
                siblings: visit.siblings,
                position: visit.position,
                parent_origin: visit.parent_origin,
                scale: self.scale,
                is_root: visit.parent.is_none(),
            };
            describe(node, &place)
        });
        let origin = (described.as_ref())
            .or(old.map(|m| &m.described))
            .map_or(visit.parent_origin, |d| d.origin);
        let at = plan.len();
        plan.push(Planned {
            id,
            parent: visit.parent,
            parent_origin: visit.parent_origin,
            neighbours,
            described,
            children: None,
        });
        let kids = node.children();
        for position in 0..kids.len() {
            let child_visit = Visit {
                id: kids[position],
                parent: Some(id),
                siblings: kids,
                position,
                parent_origin: origin,
                forced: visit.forced,
            };
            self.plan_node(update, &child_visit, changed, reached, plan);
        }
        // The children this node holds: those it reached first, once each.
        let mine = |(i, k): &(usize, &NodeId)| {
            reached.get(*k) == Some(&Some(id)) && !kids[..*i].contains(*k)
        };
        let children = || kids.iter().enumerate().filter(mine).map(|(_, k)| *k);
        if !old.is_some_and(|m| children().eq(m.children.iter().copied())) {
            plan[at].children = Some(children().collect());
        }
        true
    }

    /// Forgets the nodes this update did not reach; their removals.
    fn remove_unreached(&mut self, reached: &HashMap<NodeId, Option<NodeId>>) -> Vec<DomOp> {
        let mut ops = Vec::new();
        self.nodes.retain(|id, _| {
            let keep = reached.contains_key(id);
            if !keep {
                ops.push(DomOp::Remove { id: *id });
            }
            keep
        });
        ops
    }

    /// A [`DomOp::Focus`] when egui's focus moved to a mirrored node.
    fn follow_focus(&mut self, update: &TreeUpdate, ops: &mut Vec<DomOp>) {
        if self.focus == Some(update.focus) {
            return;
        }
        self.focus = Some(update.focus);
        if self.root != Some(update.focus) && self.nodes.contains_key(&update.focus) {
            ops.push(DomOp::Focus { id: update.focus });
        }
    }

    /// The element of `id`, as last mirrored.
    pub fn element(&self, id: NodeId) -> Option<&Element> {
        self.nodes.get(&id).map(|m| &m.described.element)
    }

    /// The mirrored children of `id`, in page order.
    pub fn children(&self, id: NodeId) -> &[NodeId] {
        self.nodes.get(&id).map_or(&[], |m| &m.children)
    }

    /// The root's node.
    pub fn root(&self) -> Option<NodeId> {
        self.root.filter(|r| self.nodes.contains_key(r))
    }

    /// How many nodes the last update described (anew, or for the first
    /// time): none when the tree did not change.
    pub fn described_last(&self) -> usize {
        self.described
    }

    /// How many elements the mirror holds.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// No element yet.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The node `id` as last mirrored, and its description.
    pub fn mirrored(&self, id: NodeId) -> Option<(&Node, &Described)> {
        self.nodes.get(&id).map(|m| (&m.node, &m.described))
    }
}

/// A node reached from its parent.
struct Visit<'a> {
    id: NodeId,
    parent: Option<NodeId>,
    siblings: &'a [NodeId],
    position: usize,
    parent_origin: [f64; 2],
    /// Describe it again whatever changed (a new scale).
    forced: bool,
}
