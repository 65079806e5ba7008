//! The controller an analysis of the walker runs under: none (passive), a
//! policy, or virtual gravity (Asano & Yamakita 2001; the listing's
//! `controller_vg`), borrowed ([`ControlRef`]) or owned ([`Control`]).

use crate::control::{Policy, VirtualGravity};
use crate::sim::{Controller, Passive};

/// A borrowed controller of the walker.
#[derive(Clone, Copy, Debug)]
pub enum ControlRef<'a> {
    /// No torques.
    Passive,
    /// A fitted, learned or imported policy.
    Policy(&'a Policy),
    /// Gravity tilted to a virtual slope.
    VirtualGravity(&'a VirtualGravity),
}

impl<'a> From<Option<&'a Policy>> for ControlRef<'a> {
    fn from(policy: Option<&'a Policy>) -> Self {
        policy.map_or(Self::Passive, Self::Policy)
    }
}

impl<'a> ControlRef<'a> {
    /// The controller to simulate with.
    pub fn controller(self) -> &'a dyn Controller {
        match self {
            Self::Passive => &Passive,
            Self::Policy(p) => p,
            Self::VirtualGravity(v) => v,
        }
    }

    /// The policy, if it is one.
    pub fn policy(self) -> Option<&'a Policy> {
        match self {
            Self::Policy(p) => Some(p),
            _ => None,
        }
    }

    /// True without torques.
    pub fn is_passive(self) -> bool {
        matches!(self, Self::Passive)
    }

    /// An owned copy.
    pub fn to_owned(self) -> Control {
        match self {
            Self::Passive => Control::Passive,
            Self::Policy(p) => Control::Policy(p.clone()),
            Self::VirtualGravity(v) => Control::VirtualGravity(*v),
        }
    }
}

/// An owned controller of the walker, for work that outlives a frame.
#[derive(Clone, Debug)]
pub enum Control {
    /// No torques.
    Passive,
    /// A policy (copies share its basis).
    Policy(Policy),
    /// Gravity tilted to a virtual slope.
    VirtualGravity(VirtualGravity),
}

impl Control {
    /// Borrows it.
    pub fn as_ref(&self) -> ControlRef<'_> {
        match self {
            Self::Passive => ControlRef::Passive,
            Self::Policy(p) => ControlRef::Policy(p),
            Self::VirtualGravity(v) => ControlRef::VirtualGravity(v),
        }
    }
}
