//! The attribute and text changes from one description of an element to
//! the next (both have their attributes sorted).

use egui::accesskit::NodeId;

use super::DomOp;
use super::element::Element;

/// Appends to `ops` what turns `old` into `new` (same tag).
pub fn element(id: NodeId, old: &Element, new: &Element, ops: &mut Vec<DomOp>) {
    let (mut a, mut b) = (old.attrs.iter().peekable(), new.attrs.iter().peekable());
    loop {
        match (a.peek(), b.peek()) {
            (None, None) => break,
            (Some((attr, _)), None) => {
                ops.push(DomOp::RemoveAttr { id, attr: *attr });
                a.next();
            }
            (None, Some((attr, value))) => {
                set(id, *attr, value, ops);
                b.next();
            }
            (Some((x, old_value)), Some((y, value))) => {
                if x < y {
                    ops.push(DomOp::RemoveAttr { id, attr: *x });
                    a.next();
                } else if y < x {
                    set(id, *y, value, ops);
                    b.next();
                } else {
                    if old_value != value {
                        set(id, *y, value, ops);
                    }
                    a.next();
                    b.next();
                }
            }
        }
    }
    if old.text != new.text {
        ops.push(DomOp::SetText {
            id,
            text: new.text.clone(),
        });
    }
}

fn set(id: NodeId, attr: super::element::Attr, value: &str, ops: &mut Vec<DomOp>) {
    ops.push(DomOp::SetAttr {
        id,
        attr,
        value: value.to_owned(),
    });
}
