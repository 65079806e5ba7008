//! A page of elements that the mirror's operations are replayed into, as
//! the browser side applies them (an insert moves an element, a removal
//! takes it out with what it holds), and the roles and names a screen
//! reader would compute from it (the HTML-AAM rules the mirror relies on).

use std::collections::{BTreeMap, HashMap};

use egui::accesskit::NodeId;
use limit_cycle_lab::app::a11y::{Attr, DomOp, Tag, dom_id};

#[derive(Clone, Debug, PartialEq)]
pub struct El {
    pub tag: Tag,
    pub attrs: BTreeMap<&'static str, String>,
    pub text: String,
    pub children: Vec<NodeId>,
}

/// The container's content, and every element made (attached or not).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Dom {
    pub top: Vec<NodeId>,
    pub els: HashMap<NodeId, El>,
    pub focused: Option<NodeId>,
}

#[allow(dead_code)] // Each test file uses a part.
impl Dom {
    pub fn apply(&mut self, ops: &[DomOp]) {
        for op in ops {
            self.apply_one(op);
        }
    }

    fn detach(&mut self, id: NodeId) {
        self.top.retain(|c| *c != id);
        for el in self.els.values_mut() {
            el.children.retain(|c| *c != id);
        }
    }

    fn apply_one(&mut self, op: &DomOp) {
        match op {
            DomOp::Create { id, tag } => {
                self.detach(*id);
                let mut attrs = BTreeMap::new();
                for (k, v) in tag.fixed_attrs() {
                    attrs.insert(*k, (*v).to_owned());
                }
                let el = El {
                    tag: *tag,
                    attrs,
                    text: String::new(),
                    children: Vec::new(),
                };
                self.els.insert(*id, el);
            }
            DomOp::SetAttr { id, attr, value } => {
                let el = self.els.get_mut(id).expect("set on a made element");
                el.attrs.insert(attr.name(), value.clone());
            }
            DomOp::RemoveAttr { id, attr } => {
                let el = self.els.get_mut(id).expect("remove on a made element");
                el.attrs.remove(attr.name());
            }
            DomOp::SetText { id, text } => {
                self.els.get_mut(id).expect("text of a made element").text = text.clone();
            }
            DomOp::Insert { id, parent, before } => {
                assert!(
                    self.els.contains_key(id),
                    "insert of an element not made: {op:?}"
                );
                self.detach(*id);
                let list = match parent {
                    Some(p) => {
                        &mut self
                            .els
                            .get_mut(p)
                            .expect("insert into a made parent")
                            .children
                    }
                    None => &mut self.top,
                };
                let at = before.and_then(|b| list.iter().position(|c| *c == b));
                assert!(
                    before.is_none() || at.is_some(),
                    "insert before a non-child: {op:?}"
                );
                list.insert(at.unwrap_or(list.len()), *id);
            }
            DomOp::Remove { id } => {
                self.detach(*id);
                self.els.remove(id);
            }
            DomOp::Focus { id } => self.focused = Some(*id),
        }
    }

    /// The attached elements in page (reading) order.
    pub fn in_order(&self) -> Vec<NodeId> {
        let mut out = Vec::new();
        let mut stack: Vec<NodeId> = self.top.iter().rev().copied().collect();
        while let Some(id) = stack.pop() {
            out.push(id);
            if let Some(el) = self.els.get(&id) {
                stack.extend(el.children.iter().rev());
            }
        }
        out
    }

    /// What a reader gets: the attached tree only, keyed by id, with children.
    pub fn attached(&self) -> BTreeMap<u64, El> {
        self.in_order()
            .into_iter()
            .map(|id| (id.0, self.els[&id].clone()))
            .collect()
    }

    pub fn role(&self, id: NodeId) -> String {
        let el = &self.els[&id];
        if let Some(r) = el.attrs.get("role") {
            return r.clone();
        }
        match el.tag {
            Tag::Button => "button",
            Tag::Link => "link",
            Tag::Range => "slider",
            Tag::TextInput | Tag::TextArea => "textbox",
            Tag::Heading(_) => "heading",
            Tag::P => "paragraph",
            Tag::Div => "generic",
        }
        .to_owned()
    }

    fn text_content(&self, id: NodeId) -> String {
        let el = &self.els[&id];
        let mut t = el.text.clone();
        for c in &el.children {
            t.push_str(&self.text_content(*c));
        }
        t
    }

    /// The accessible name: aria-labelledby, aria-label, then the content.
    pub fn name(&self, id: NodeId) -> String {
        let el = &self.els[&id];
        if let Some(ids) = el.attrs.get(Attr::LabelledBy.name()) {
            let by_id: HashMap<String, NodeId> =
                self.els.keys().map(|k| (dom_id(*k), *k)).collect();
            let parts: Vec<String> = (ids.split(' '))
                .filter_map(|i| by_id.get(i))
                .map(|n| self.text_content(*n))
                .collect();
            return parts.join(" ");
        }
        if let Some(l) = el.attrs.get(Attr::Label.name()) {
            return l.clone();
        }
        self.text_content(id)
    }

    /// The attached elements of `role` whose name contains `name`.
    pub fn find(&self, role: &str, name: &str) -> Vec<NodeId> {
        (self.in_order().into_iter())
            .filter(|id| self.role(*id) == role && self.name(*id).contains(name))
            .collect()
    }

    /// The one attached element of `role` named with `name`.
    pub fn get(&self, role: &str, name: &str) -> NodeId {
        let found = self.find(role, name);
        assert_eq!(
            found.len(),
            1,
            "{role} {name:?}: {found:?} in\n{}",
            self.outline()
        );
        found[0]
    }

    pub fn attr(&self, id: NodeId, attr: Attr) -> Option<&str> {
        self.els[&id].attrs.get(attr.name()).map(String::as_str)
    }

    /// One line per attached element: role, name and attributes.
    pub fn outline(&self) -> String {
        let lines: Vec<String> = (self.in_order().into_iter())
            .map(|id| {
                format!(
                    "{} {:?} {:?}",
                    self.role(id),
                    self.name(id),
                    self.els[&id].attrs
                )
            })
            .collect();
        lines.join("\n")
    }
}
