//! The window of the through and tube streams (design §13, §15): a ring of
//! `len` slots from `head` over the caller's storage, in time order. It
//! holds indices only; the slots stay in the stream's storage `B`, so
//! nothing allocates.

/// Where the ring's slots are in a storage slice of length `cap`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) struct Ring {
    head: usize,
    len: usize,
}

impl Ring {
    /// How many slots are in use.
    pub(super) fn len(&self) -> usize {
        self.len
    }

    /// Slot `i` (0: the earliest); `None` past the end or in empty storage.
    pub(super) fn get<'a, T>(&self, slots: &'a [T], i: usize) -> Option<&'a T> {
        if i >= self.len || slots.is_empty() {
            return None;
        }
        slots.get((self.head + i) % slots.len())
    }

    /// Slot `i`, to change it.
    pub(super) fn get_mut<'a, T>(&self, slots: &'a mut [T], i: usize) -> Option<&'a mut T> {
        if i >= self.len || slots.is_empty() {
            return None;
        }
        let cap = slots.len();
        slots.get_mut((self.head + i) % cap)
    }

    /// The latest slot.
    pub(super) fn last<'a, T>(&self, slots: &'a [T]) -> Option<&'a T> {
        self.get(slots, self.len.checked_sub(1)?)
    }

    /// Drops the earliest slot (none in an empty ring) of a storage of
    /// `cap` slots.
    pub(super) fn pop_front(&mut self, cap: usize) {
        if self.len > 0 {
            self.head = (self.head + 1) % cap.max(1);
            self.len -= 1;
        }
    }

    /// Appends `value` after the latest slot; `false` (nothing written)
    /// when the storage is full.
    pub(super) fn push<T>(&mut self, slots: &mut [T], value: T) -> bool {
        if self.len >= slots.len() {
            return false;
        }
        self.len += 1;
        match self.get_mut(slots, self.len - 1) {
            Some(slot) => {
                *slot = value;
                true
            }
            None => false,
        }
    }

    /// Keeps the earliest `n` slots.
    pub(super) fn truncate(&mut self, n: usize) {
        self.len = self.len.min(n);
    }
}

#[cfg(test)]
mod tests {
    use super::Ring;

    #[test]
    fn wraps_round_its_storage_in_time_order() {
        let mut slots = [0; 3];
        let mut r = Ring::default();
        assert!(r.push(&mut slots, 1) && r.push(&mut slots, 2) && r.push(&mut slots, 3));
        assert!(!r.push(&mut slots, 4));
        r.pop_front(slots.len());
        assert!(r.push(&mut slots, 4));
        let seen: [Option<&i32>; 4] = [0, 1, 2, 3].map(|i| r.get(&slots, i));
        assert_eq!(seen, [Some(&2), Some(&3), Some(&4), None]);
        assert_eq!(r.last(&slots), Some(&4));
        r.truncate(1);
        assert_eq!((r.len(), r.last(&slots)), (1, Some(&2)));
        r.pop_front(slots.len());
        r.pop_front(slots.len());
        assert_eq!((r.len(), r.last(&slots)), (0, None));
        assert_eq!(r.get(&[0; 0][..], 0), None);
    }
}
