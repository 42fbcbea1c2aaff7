//! [`FieldId`]: where a value lives in a parameter struct, as code names
//! it (`Config::q.at(2)`, `Config::start.then(StartPose::s)`).

/// Where a value lives in a parameter struct: the field indices from the
/// struct down through its groups, and for an array the element.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct FieldId {
    path: [u8; FieldId::MAX_DEPTH],
    depth: u8,
    /// `u16::MAX`: the whole field.
    element: u16,
}

impl FieldId {
    /// Groups nest at most this deep.
    pub const MAX_DEPTH: usize = 4;
    const WHOLE: u16 = u16::MAX;

    /// The `i`-th field of a struct.
    pub const fn field(i: usize) -> Self {
        assert!(i < 256, "at most 256 fields per struct");
        let mut path = [0; Self::MAX_DEPTH];
        path[0] = i as u8;
        FieldId {
            path,
            depth: 1,
            element: Self::WHOLE,
        }
    }

    /// `inner`, a field of the group `self`, seen from `self`'s struct.
    pub const fn then(self, inner: FieldId) -> Self {
        assert!(
            self.element == Self::WHOLE,
            "an array element has no fields"
        );
        let depth = self.depth as usize + inner.depth as usize;
        assert!(depth <= Self::MAX_DEPTH, "groups nested too deep");
        let mut path = self.path;
        let mut i = 0;
        while i < inner.depth as usize {
            path[self.depth as usize + i] = inner.path[i];
            i += 1;
        }
        FieldId {
            path,
            depth: depth as u8,
            element: inner.element,
        }
    }

    /// Element `e` (0-based) of an array field.
    pub const fn at(self, e: usize) -> Self {
        assert!(e < Self::WHOLE as usize, "array too long");
        FieldId {
            element: e as u16,
            ..self
        }
    }

    /// The field without its element.
    pub const fn whole(self) -> Self {
        FieldId {
            element: Self::WHOLE,
            ..self
        }
    }

    /// Field indices from the root struct down.
    pub fn path(&self) -> &[u8] {
        &self.path[..self.depth as usize]
    }

    /// The element of an array field, if one.
    pub fn element(&self) -> Option<usize> {
        (self.element != Self::WHOLE).then_some(self.element as usize)
    }
}

impl std::fmt::Debug for FieldId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "FieldId{:?}", self.path())?;
        match self.element() {
            Some(e) => write!(f, "[{e}]"),
            None => Ok(()),
        }
    }
}
