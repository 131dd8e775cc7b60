//! Opaque handles: a `Box` of `Tagged<T>` whose first field is a magic
//! number per handle kind. C sees only `jp_segment *`, `jp_path *`, `jp_stream *`.
//!
//! The tag makes a handle of the wrong kind (a `jp_path *` cast to a
//! `jp_segment *`) a `JP_BAD_HANDLE` instead of a misread: every handle is
//! an allocation of at least 8 bytes, aligned to 8, starting with the tag,
//! so reading the tag of either kind is defined. `free` clears the tag, so
//! a double free or a use after free is *usually* caught too, but that
//! reads freed memory and cannot be guaranteed: it is the caller's bug.

use crate::boundary::Failure;
use crate::error::jp_error;

/// A value behind a magic tag.
#[repr(C)]
pub(crate) struct Tagged<T> {
    tag: u64,
    pub(crate) value: T,
}

/// A kind of handle: its opaque C type and its tag.
pub(crate) trait HandleKind: Sized {
    /// The opaque type C holds a pointer to.
    type Opaque;
    /// Distinct per kind; never 0 (the tag of a freed handle).
    const TAG: u64;
}

/// Moves `value` to the heap; the pointer C gets.
pub(crate) fn into_handle<T: HandleKind>(value: T) -> *mut T::Opaque {
    Box::into_raw(Box::new(Tagged { tag: T::TAG, value })).cast()
}

/// The value behind a handle, checked for NULL, alignment and its tag.
///
/// # Safety
/// `h` is NULL or was returned by [`into_handle`] for some kind and not yet
/// freed (the tag check catches the wrong kind).
pub(crate) unsafe fn borrow<'a, T: HandleKind>(h: *const T::Opaque) -> Result<&'a T, Failure> {
    if h.is_null() {
        return Err(Failure::null("the handle is NULL"));
    }
    let tagged = h.cast::<Tagged<T>>();
    // SAFETY: every live handle is a Tagged<_> with the u64 tag at offset
    // 0 (repr(C)), so reading a u64 there is in bounds and aligned if the
    // pointer is one (alignment checked first).
    if !tagged.is_aligned() || unsafe { tagged.cast::<u64>().read() } != T::TAG {
        return Err(Failure::Binding(
            jp_error::JP_BAD_HANDLE,
            "the handle is not of this kind, or was already freed",
        ));
    }
    // SAFETY: the tag says this allocation is a live Tagged<T>.
    Ok(unsafe { &(*tagged).value })
}

/// The value behind a handle, mutably (for handles that change state:
/// `jp_stream`), with the checks of [`borrow`].
///
/// # Safety
/// As [`borrow`], and no other reference to the value is live for `'a`
/// (the caller does not use one handle from two threads at once).
pub(crate) unsafe fn borrow_mut<'a, T: HandleKind>(
    h: *mut T::Opaque,
) -> Result<&'a mut T, Failure> {
    // SAFETY: forwarded contract; checks NULL, alignment and the tag.
    unsafe { borrow::<T>(h) }?;
    // SAFETY: the tag says this allocation is a live Tagged<T>, and the
    // caller promises the access is exclusive.
    Ok(unsafe { &mut (*h.cast::<Tagged<T>>()).value })
}

/// Frees a handle; NULL and handles of another kind are ignored.
///
/// # Safety
/// As [`borrow`]; `h` is not used afterwards.
pub(crate) unsafe fn free<T: HandleKind>(h: *mut T::Opaque) {
    // SAFETY: forwarded contract.
    if unsafe { borrow::<T>(h) }.is_err() {
        return;
    }
    let tagged = h.cast::<Tagged<T>>();
    // SAFETY: the tag check says `tagged` came from Box::into_raw of a
    // Tagged<T> and is live. Clear the tag (volatile: the store must not be
    // elided as dead before the deallocation) and give the Box back.
    unsafe {
        core::ptr::addr_of_mut!((*tagged).tag).write_volatile(0);
        drop(Box::from_raw(tagged));
    }
}
