//! The set of inequality rows held at equality: returned by a solve, passed back to warm-start
//! the next one.

/// A subset of the `MI` inequality rows. Fixed size, `Copy`, no allocation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ActiveSet<const MI: usize> {
    members: [bool; MI],
}

impl<const MI: usize> Default for ActiveSet<MI> {
    fn default() -> Self {
        Self::empty()
    }
}

impl<const MI: usize> ActiveSet<MI> {
    /// No row active.
    #[must_use]
    pub const fn empty() -> Self {
        Self {
            members: [false; MI],
        }
    }

    /// Whether inequality `row` is in the set (false for rows out of range).
    #[must_use]
    pub fn contains(&self, row: usize) -> bool {
        self.members.get(row).copied().unwrap_or(false)
    }

    /// Adds `row`; hands it back if it is out of range.
    pub fn insert(&mut self, row: usize) -> Result<(), usize> {
        match self.members.get_mut(row) {
            Some(member) => {
                *member = true;
                Ok(())
            }
            None => Err(row),
        }
    }

    /// Removes `row` (a no-op when absent or out of range).
    pub fn remove(&mut self, row: usize) {
        if let Some(member) = self.members.get_mut(row) {
            *member = false;
        }
    }

    /// Number of rows in the set.
    #[must_use]
    pub fn len(&self) -> usize {
        self.members.iter().filter(|m| **m).count()
    }

    /// True when no row is in the set.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        !self.members.iter().any(|m| *m)
    }

    /// The rows in the set, in increasing order.
    pub fn iter(&self) -> impl Iterator<Item = usize> + '_ {
        self.members
            .iter()
            .enumerate()
            .filter_map(|(row, member)| member.then_some(row))
    }
}
