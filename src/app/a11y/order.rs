//! The fewest inserts that put a parent's children into their new order,
//! given the order they had (reading order is tree order).

use egui::accesskit::NodeId;

use super::DomOp;

/// Appends to `ops` the inserts that turn the children `old` of `parent`
/// into `new`. Children of `old` that are not in `new` are gone (removed,
/// or moved to another parent by that parent's inserts); children of `new`
/// that are not in `old` are new here. Nothing when the lists are equal.
pub fn reorder(parent: Option<NodeId>, old: &[NodeId], new: &[NodeId], ops: &mut Vec<DomOp>) {
    if old == new {
        return;
    }
    // The children as the page holds them, updated with each insert.
    let mut page: Vec<NodeId> = old.iter().filter(|c| new.contains(c)).copied().collect();
    let mut before: Option<NodeId> = None;
    for &child in new.iter().rev() {
        let at = page.iter().position(|c| *c == child);
        let next = at.and_then(|i| page.get(i + 1).copied());
        if at.is_none() || next != before {
            if let Some(i) = at {
                page.remove(i);
            }
            let to = before.and_then(|b| page.iter().position(|c| *c == b));
            page.insert(to.unwrap_or(page.len()), child);
            ops.push(DomOp::Insert {
                id: child,
                parent,
                before,
            });
        }
        before = Some(child);
    }
}
